#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "lamarck_core/body.hpp"
#include "lamarck_core/random.hpp"
#include "lamarck_core/tree_edit_distance.hpp"

/// The random stream of this test's own draws (a value no lamarck::RandomPurpose takes).
constexpr std::uint64_t kTestStream = 8;

using lamarck::Body;
using lamarck::BodyTreeLabels;
using lamarck::LabelledTree;
using lamarck::parseBracketTree;
using lamarck::toBracket;
using lamarck::treeEditDistance;
namespace slot = lamarck::slot;

namespace {

constexpr int kCore = 0;
constexpr int kBrick = 1;
constexpr int kHinge = 2;

int distance(const std::string& a, const std::string& b) {
  return treeEditDistance(parseBracketTree(a), parseBracketTree(b));
}

std::string parseError(const std::string& text) {
  try {
    parseBracketTree(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string validationError(const LabelledTree& tree) {
  try {
    lamarck::validateTree(tree);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

/// A second, independent exact distance: the ordered forest recursion on rightmost roots, memoised.
/// A forest is the list of its root nodes, left to right, in one of the two trees.
class ForestEditDistance {
 public:
  ForestEditDistance(LabelledTree a, LabelledTree b) : a_(std::move(a)), b_(std::move(b)) {}

  int treeDistance() { return forestDistance({0}, {0}); }

 private:
  using Forest = std::vector<int>;

  int forestDistance(const Forest& f, const Forest& g) {
    if (f.empty() && g.empty()) {
      return 0;
    }
    const std::string key = memoKey(f, g);
    const auto found = memo_.find(key);
    if (found != memo_.end()) {
      return found->second;
    }
    int best = 0;
    if (g.empty()) {
      best = forestDistance(withoutRightmostRoot(a_, f), g) + 1;
    } else if (f.empty()) {
      best = forestDistance(f, withoutRightmostRoot(b_, g)) + 1;
    } else {
      const auto v = static_cast<std::size_t>(f.back());
      const auto w = static_cast<std::size_t>(g.back());
      const int delete_v = forestDistance(withoutRightmostRoot(a_, f), g) + 1;
      const int insert_w = forestDistance(f, withoutRightmostRoot(b_, g)) + 1;
      const Forest f_rest(f.begin(), f.end() - 1);
      const Forest g_rest(g.begin(), g.end() - 1);
      const int match_v_w = forestDistance(a_.children[v], b_.children[w]) + forestDistance(f_rest, g_rest) +
                            (a_.labels[v] == b_.labels[w] ? 0 : 1);
      best = std::min({delete_v, insert_w, match_v_w});
    }
    memo_.emplace(key, best);
    return best;
  }

  /// The forest with its rightmost root removed and that root's children in its place.
  static Forest withoutRightmostRoot(const LabelledTree& tree, const Forest& forest) {
    Forest out(forest.begin(), forest.end() - 1);
    const auto& kids = tree.children[static_cast<std::size_t>(forest.back())];
    out.insert(out.end(), kids.begin(), kids.end());
    return out;
  }

  static std::string memoKey(const Forest& f, const Forest& g) {
    std::string key;
    for (int node : f) {
      key += std::to_string(node) + ',';
    }
    key += '|';
    for (int node : g) {
      key += std::to_string(node) + ',';
    }
    return key;
  }

  LabelledTree a_;
  LabelledTree b_;
  std::unordered_map<std::string, int> memo_;
};

/// A random ordered tree: each new node joins a uniformly chosen earlier node at a uniformly chosen
/// place among its children, so node numbers are not in preorder.
LabelledTree randomTree(lamarck::Rng& rng, int size, const std::string& alphabet) {
  LabelledTree tree;
  for (int node = 0; node < size; ++node) {
    tree.labels.emplace_back(1, alphabet[rng.below(alphabet.size())]);
    tree.children.emplace_back();
    if (node > 0) {
      auto& siblings = tree.children[rng.below(static_cast<std::uint64_t>(node))];
      const auto place = static_cast<std::ptrdiff_t>(rng.below(siblings.size() + 1));
      siblings.insert(siblings.begin() + place, node);
    }
  }
  return tree;
}

lamarck::Rng testRng(std::uint64_t stream) {
  const auto purpose = kTestStream;
  return lamarck::Rng(lamarck::deriveSeed(20240607, {purpose, stream}));
}

/// core; brick at the core's front; hinge (rotated) at the core's left; hinge at the brick's right;
/// brick on that hinge.
Body exampleBody() {
  return Body::fromSpecs({{kCore, 0, -1, 0},
                          {kBrick, 0, 0, slot::kCoreFront},
                          {kHinge, 1, 0, slot::kCoreLeft},
                          {kHinge, 0, 1, slot::kBrickRight},
                          {kBrick, 0, 3, slot::kHingeAttachment}},
                         10);
}

/// exampleBody without the last brick, and with the hinge at the core's left not rotated.
Body smallerExampleBody() {
  return Body::fromSpecs({{kCore, 0, -1, 0},
                          {kBrick, 0, 0, slot::kCoreFront},
                          {kHinge, 0, 0, slot::kCoreLeft},
                          {kHinge, 0, 1, slot::kBrickRight}},
                         10);
}

Body coreWithBrickAt(int core_slot) { return Body::fromSpecs({{kCore, 0, -1, 0}, {kBrick, 0, 0, core_slot}}, 10); }

}  // namespace

TEST(BracketNotation, ParsesLabelsAndChildrenInPreorder) {
  const LabelledTree tree = parseBracketTree("{a{b}{c{d}}}");
  EXPECT_EQ(tree.labels, (std::vector<std::string>{"a", "b", "c", "d"}));
  EXPECT_EQ(tree.children, (std::vector<std::vector<int>>{{1, 2}, {}, {3}, {}}));
}

TEST(BracketNotation, RoundTripsThroughToBracket) {
  for (const std::string text : {"{a}", "{}", "{a{b}{c}}", "{f{d{a}{c{b}}}{e}}", "{x y{ }{hinge90@left}{-1.5}}",
                                 "{core{brick{hinge{brick}}}{hinge90}}"}) {
    EXPECT_EQ(toBracket(parseBracketTree(text)), text);
  }
}

TEST(BracketNotation, RoundTripsRandomTrees) {
  lamarck::Rng rng = testRng(1);
  for (int trial = 0; trial < 100; ++trial) {
    const LabelledTree tree = randomTree(rng, 1 + static_cast<int>(rng.below(15)), "abc");
    const std::string text = toBracket(tree);
    EXPECT_EQ(toBracket(parseBracketTree(text)), text);
    EXPECT_EQ(treeEditDistance(tree, parseBracketTree(text)), 0);
  }
}

TEST(BracketNotation, IgnoresWhitespaceBetweenNodesButKeepsLabelsVerbatim) {
  EXPECT_EQ(toBracket(parseBracketTree("  {a{b}\n  {c}\t}\n")), "{a{b}{c}}");
  // A label runs to the next brace, so a space before the first child belongs to it.
  EXPECT_EQ(parseBracketTree("{a {b}}").labels[0], "a ");
}

TEST(BracketNotation, RejectsMalformedInputWithPosition) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "empty input"},
      {"  \n", "empty input"},
      {"a{b}", "expected '{' at position 0, found 'a'"},
      {"}", "expected '{' at position 0, found '}'"},
      {"{a{b}", "input ends with 1 node(s) unclosed, the innermost opened at position 0"},
      {"{a{b{c", "input ends with 3 node(s) unclosed, the innermost opened at position 4"},
      {"{a{b}}}", "trailing text at position 6"},
      {"{a}{b}", "trailing text at position 3"},
      {"{a} x", "trailing text at position 4"},
      {"{a{b}c}", "unexpected 'c' at position 5"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string message = parseError(text);
    EXPECT_NE(message.find(expected), std::string::npos) << "input \"" << text << "\" gave: " << message;
    EXPECT_EQ(message.rfind("parseBracketTree: ", 0), 0U) << message;
  }
}

TEST(BracketNotation, ToBracketRejectsBracesInLabels) {
  LabelledTree tree = parseBracketTree("{a{b}}");
  tree.labels[1] = "b}";
  EXPECT_THROW(toBracket(tree), std::invalid_argument);
}

TEST(TreeValidation, RejectsMalformedTrees) {
  EXPECT_NE(validationError(LabelledTree{}).find("at least one node"), std::string::npos);
  EXPECT_NE(validationError(LabelledTree{{"a", "b"}, {{1}}}).find("2 labels but 1 child lists"), std::string::npos);
  EXPECT_NE(validationError(LabelledTree{{"a", "b"}, {{2}, {}}}).find("has child 2"), std::string::npos);
  EXPECT_NE(validationError(LabelledTree{{"a", "b"}, {{1}, {0}}}).find("has child 0"), std::string::npos);
  EXPECT_NE(validationError(LabelledTree{{"a", "b", "c"}, {{1, 2}, {2}, {}}}).find("child of both node 0 and node 1"),
            std::string::npos);
  EXPECT_NE(validationError(LabelledTree{{"a", "b", "c"}, {{}, {2}, {1}}}).find("not reachable from the root"),
            std::string::npos);
  EXPECT_EQ(validationError(LabelledTree{{"a", "b", "c"}, {{2}, {}, {1}}}), "");
  EXPECT_THROW(treeEditDistance(LabelledTree{{"a", "b"}, {{1}, {0}}}, parseBracketTree("{a}")), std::invalid_argument);
}

TEST(TreeEditDistance, IdenticalTreesAreAtDistanceZero) {
  EXPECT_EQ(distance("{a}", "{a}"), 0);
  EXPECT_EQ(distance("{f{d{a}{c{b}}}{e}}", "{f{d{a}{c{b}}}{e}}"), 0);
}

TEST(TreeEditDistance, SingleNodesDifferByTheirLabel) {
  EXPECT_EQ(distance("{a}", "{b}"), 1);
  EXPECT_EQ(distance("{}", "{a}"), 1);
}

TEST(TreeEditDistance, OneRelabelCostsOne) {
  EXPECT_EQ(distance("{a{b}{c}}", "{a{b}{x}}"), 1);
  EXPECT_EQ(distance("{a{b}{c}}", "{x{b}{c}}"), 1);
}

TEST(TreeEditDistance, OneInsertionOrDeletionCostsOne) {
  EXPECT_EQ(distance("{a{b}{c}}", "{a{b}{d}{c}}"), 1);
  EXPECT_EQ(distance("{a{b}{d}{c}}", "{a{b}{c}}"), 1);
  // An inserted node adopts consecutive siblings; deleting it gives them back to its parent.
  EXPECT_EQ(distance("{a{b}{c}}", "{a{x{b}{c}}}"), 1);
  EXPECT_EQ(distance("{a{x{b}{c}}}", "{a{b}{c}}"), 1);
  // A new root above the old one.
  EXPECT_EQ(distance("{a}", "{r{a}}"), 1);
}

TEST(TreeEditDistance, SiblingOrderMatters) { EXPECT_EQ(distance("{a{b}{c}}", "{a{c}{b}}"), 2); }

TEST(TreeEditDistance, ZhangShashaClassicExample) {
  // f(d(a c(b)) e) to f(c(d(a b)) e): delete c (b moves up under d), then insert c above d. Both
  // trees have 6 nodes, so a single operation would be a relabel, which cannot change the shape.
  EXPECT_EQ(distance("{f{d{a}{c{b}}}{e}}", "{f{c{d{a}{b}}}{e}}"), 2);
  EXPECT_EQ(distance("{f{c{d{a}{b}}}{e}}", "{f{d{a}{c{b}}}{e}}"), 2);
}

TEST(TreeEditDistance, HandlesDeepPaths) {
  std::string long_path;
  std::string short_path;
  for (int i = 0; i < 2000; ++i) {
    long_path += "{a";
    if (i < 500) {
      short_path += "{a";
    }
  }
  long_path += std::string(2000, '}');
  short_path += std::string(500, '}');
  EXPECT_EQ(distance(long_path, short_path), 1500);
}

TEST(TreeEditDistance, IsSymmetricAndObeysTheTriangleInequality) {
  lamarck::Rng rng = testRng(2);
  for (int trial = 0; trial < 300; ++trial) {
    const LabelledTree a = randomTree(rng, 1 + static_cast<int>(rng.below(12)), "abc");
    const LabelledTree b = randomTree(rng, 1 + static_cast<int>(rng.below(12)), "abc");
    const LabelledTree c = randomTree(rng, 1 + static_cast<int>(rng.below(12)), "abc");
    const int ab = treeEditDistance(a, b);
    const int bc = treeEditDistance(b, c);
    const int ac = treeEditDistance(a, c);
    EXPECT_EQ(ab, treeEditDistance(b, a)) << toBracket(a) << " " << toBracket(b);
    EXPECT_LE(ac, ab + bc) << toBracket(a) << " " << toBracket(b) << " " << toBracket(c);
    EXPECT_EQ(ab == 0, toBracket(a) == toBracket(b));
    // Every node of the larger tree beyond the other's size must be inserted or deleted; mapping
    // only the roots onto each other costs at most |a| + |b| - 1.
    const int size_a = static_cast<int>(a.size());
    const int size_b = static_cast<int>(b.size());
    EXPECT_GE(ab, std::abs(size_a - size_b));
    EXPECT_LE(ab, size_a + size_b - 1);
  }
}

TEST(TreeEditDistance, AgreesWithTheForestRecursionOnRandomSmallTrees) {
  lamarck::Rng rng = testRng(3);
  int relabelled_pairs_that_differ = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const LabelledTree a = randomTree(rng, 1 + static_cast<int>(rng.below(9)), "abc");
    const LabelledTree b = randomTree(rng, 1 + static_cast<int>(rng.below(9)), "abc");
    const int expected = ForestEditDistance(a, b).treeDistance();
    ASSERT_EQ(treeEditDistance(a, b), expected) << toBracket(a) << " " << toBracket(b);
    // Same shapes with different labels: the distance then counts relabels.
    LabelledTree relabelled = a;
    for (auto& label : relabelled.labels) {
      label = std::string(1, "abc"[rng.below(3)]);
    }
    const int relabel_distance = ForestEditDistance(a, relabelled).treeDistance();
    ASSERT_EQ(treeEditDistance(a, relabelled), relabel_distance) << toBracket(a) << " " << toBracket(relabelled);
    relabelled_pairs_that_differ += relabel_distance > 0 ? 1 : 0;
  }
  EXPECT_GT(relabelled_pairs_that_differ, 500);
}

TEST(BodyTree, LabelsTypeAndRotationWithChildrenInSlotOrder) {
  const Body body = exampleBody();
  const LabelledTree tree = lamarck::bodyTree(body);
  EXPECT_EQ(tree.size(), body.size());
  EXPECT_EQ(toBracket(tree), "{core{brick{hinge{brick}}}{hinge90}}");
}

TEST(BodyTree, CanNameTheParentSlotInEachLabel) {
  EXPECT_EQ(toBracket(lamarck::bodyTree(exampleBody(), BodyTreeLabels::kTypeRotationAndSlot)),
            "{core{brick@front{hinge@right{brick@attachment}}}{hinge90@left}}");
}

TEST(BodyTree, ReproducesTheAuthorsRevolve2Trees) {
  // Revolve2 order: core front, right, back, left; brick front, right, left; "e" for empty slots.
  EXPECT_EQ(toBracket(lamarck::bodyTree(exampleBody(), BodyTreeLabels::kRevolve2WithEmptySlots)),
            "{c{b{e}{a{b{e}{e}{e}}}{e}}{e}{e}{a{e}}}");
  const Body core_alone = Body::fromSpecs({{kCore, 0, -1, 0}}, 10);
  EXPECT_EQ(toBracket(lamarck::bodyTree(core_alone, BodyTreeLabels::kRevolve2WithEmptySlots)), "{c{e}{e}{e}{e}}");
  // A hinge at a brick's left slot is Revolve2's third brick child, not the second.
  const Body left_hinge =
      Body::fromSpecs({{kCore, 0, -1, 0}, {kBrick, 0, 0, slot::kCoreFront}, {kHinge, 1, 1, slot::kBrickLeft}}, 10);
  EXPECT_EQ(toBracket(lamarck::bodyTree(left_hinge, BodyTreeLabels::kRevolve2WithEmptySlots)),
            "{c{b{e}{e}{a{e}}}{e}{e}{e}}");
}

TEST(BodyTree, DistanceBetweenTwoExampleBodies) {
  const Body a = exampleBody();
  const Body b = smallerExampleBody();
  // {core{brick{hinge{brick}}}{hinge90}} to {core{brick{hinge}}{hinge}}: delete the last brick and
  // relabel hinge90. No fewer: one node must go, and a has only one "hinge" where b has two.
  EXPECT_EQ(lamarck::bodyTreeEditDistance(a, b), 2);
  EXPECT_EQ(lamarck::bodyTreeEditDistance(a, b, BodyTreeLabels::kTypeRotationAndSlot), 2);
  // Revolve2 trees of 13 and 10 nodes that ignore rotation: delete the brick and two of its three
  // "e" leaves, the third taking the hinge's now empty slot. No fewer than the 3 nodes in excess.
  EXPECT_EQ(lamarck::bodyTreeEditDistance(a, b, BodyTreeLabels::kRevolve2WithEmptySlots), 3);
}

TEST(BodyTree, MovingAModuleToAnotherSlot) {
  const Body front = coreWithBrickAt(slot::kCoreFront);
  const Body right = coreWithBrickAt(slot::kCoreRight);
  // Without slots in labels or placeholders, both are {core{brick}}.
  EXPECT_EQ(lamarck::bodyTreeEditDistance(front, right), 0);
  EXPECT_EQ(lamarck::bodyTreeEditDistance(front, right, BodyTreeLabels::kTypeRotationAndSlot), 1);
  // {c{b{e}{e}{e}}{e}{e}{e}} to {c{e}{b{e}{e}{e}}{e}{e}}: delete b, then insert b above the 2nd..4th
  // "e". A single relabel cannot move the subtree, and the sizes are equal.
  EXPECT_EQ(lamarck::bodyTreeEditDistance(front, right, BodyTreeLabels::kRevolve2WithEmptySlots), 2);
  for (const BodyTreeLabels labels : {BodyTreeLabels::kTypeAndRotation, BodyTreeLabels::kTypeRotationAndSlot,
                                      BodyTreeLabels::kRevolve2WithEmptySlots}) {
    EXPECT_EQ(lamarck::bodyTreeEditDistance(front, right, labels),
              ForestEditDistance(lamarck::bodyTree(front, labels), lamarck::bodyTree(right, labels)).treeDistance());
  }
}
