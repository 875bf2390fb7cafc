#include "lamarck_core/tree_edit_distance.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace lamarck {

namespace {

bool isBrace(char c) { return c == '{' || c == '}'; }

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

std::size_t skipSpaces(const std::string& text, std::size_t at) {
  while (at < text.size() && isSpace(text[at])) {
    ++at;
  }
  return at;
}

[[noreturn]] void rejectBracket(const std::string& problem) {
  throw std::invalid_argument("parseBracketTree: " + problem);
}

std::string describeChar(char c) { return std::string("'") + c + "'"; }

/// A tree in postorder, 1-based as in Zhang and Shasha's paper so that index 0 can stand for the
/// empty forest.
struct PostorderTree {
  std::vector<int> label_ids;  ///< label_ids[k]: label of the k-th node in postorder.
  std::vector<int> leftmost;   ///< leftmost[k]: postorder index of the leftmost leaf below k.
  std::vector<int> keyroots;   ///< The root and every node with a left sibling, ascending.
};

PostorderTree toPostorder(const LabelledTree& tree, std::unordered_map<std::string, int>& label_ids) {
  const std::size_t n = tree.size();
  PostorderTree out;
  out.label_ids.assign(n + 1, 0);
  out.leftmost.assign(n + 1, 0);
  std::vector<int> postorder_index(n, 0);
  // Iterative depth-first search, so that deep trees cannot overflow the call stack. Each frame
  // is a node and how many of its children have been visited.
  std::vector<std::pair<int, std::size_t>> stack{{0, 0}};
  int next_index = 0;
  while (!stack.empty()) {
    auto& [node, visited] = stack.back();
    const auto& kids = tree.children[static_cast<std::size_t>(node)];
    if (visited < kids.size()) {
      const int child = kids[visited];
      ++visited;
      stack.emplace_back(child, 0);
      continue;
    }
    const int k = ++next_index;
    const auto uk = static_cast<std::size_t>(k);
    postorder_index[static_cast<std::size_t>(node)] = k;
    const std::string& label = tree.labels[static_cast<std::size_t>(node)];
    out.label_ids[uk] = label_ids.emplace(label, static_cast<int>(label_ids.size())).first->second;
    if (kids.empty()) {
      out.leftmost[uk] = k;
    } else {
      const int first_child = postorder_index[static_cast<std::size_t>(kids.front())];
      out.leftmost[uk] = out.leftmost[static_cast<std::size_t>(first_child)];
    }
    stack.pop_back();
  }
  // A node is a keyroot when no later node in postorder shares its leftmost leaf: it is then the
  // highest node of its leftmost path.
  std::vector<bool> leftmost_taken(n + 1, false);
  for (std::size_t k = n; k >= 1; --k) {
    const auto leaf = static_cast<std::size_t>(out.leftmost[k]);
    if (!leftmost_taken[leaf]) {
      leftmost_taken[leaf] = true;
      out.keyroots.push_back(static_cast<int>(k));
    }
  }
  std::reverse(out.keyroots.begin(), out.keyroots.end());
  return out;
}

std::string moduleLabel(const Module& module) {
  return moduleTypeName(module.type) + (module.rotation != 0 ? "90" : "");
}

/// Revolve2's one-letter names of the module types, as in the authors' body_to_tree_recur.
const char* revolve2Label(ModuleType type) {
  switch (type) {
    case ModuleType::kCore:
      return "c";
    case ModuleType::kBrick:
      return "b";
    case ModuleType::kHinge:
      return "a";
  }
  return "?";
}

/// Our slot number at Revolve2's child index `index`. Revolve2 numbers brick slots front 0,
/// right 1, left 2; body.hpp numbers them front 0, left 1, right 2. Core and hinge agree.
int slotAtRevolve2Index(ModuleType type, int index) {
  if (type == ModuleType::kBrick) {
    return std::array<int, 3>{slot::kBrickFront, slot::kBrickRight, slot::kBrickLeft}.at(
        static_cast<std::size_t>(index));
  }
  return index;
}

/// The children of a module as Revolve2 lists them: one entry per slot, -1 where it is empty.
std::vector<int> revolve2Children(const Body& body, int module_index) {
  const Module& module = body.module(module_index);
  const int slots = slotCount(module.type);
  std::vector<int> by_slot(static_cast<std::size_t>(slots), -1);
  for (int child : module.children) {
    by_slot[static_cast<std::size_t>(body.module(child).slot)] = child;
  }
  std::vector<int> ordered;
  ordered.reserve(by_slot.size());
  for (int index = 0; index < slots; ++index) {
    ordered.push_back(by_slot[static_cast<std::size_t>(slotAtRevolve2Index(module.type, index))]);
  }
  return ordered;
}

}  // namespace

void validateTree(const LabelledTree& tree) {
  const std::size_t n = tree.size();
  if (n == 0) {
    throw std::invalid_argument("LabelledTree: a tree has at least one node (the root, node 0)");
  }
  if (tree.children.size() != n) {
    std::ostringstream out;
    out << "LabelledTree: " << n << " labels but " << tree.children.size() << " child lists";
    throw std::invalid_argument(out.str());
  }
  std::vector<int> parent(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    for (int child : tree.children[i]) {
      if (child <= 0 || static_cast<std::size_t>(child) >= n) {
        std::ostringstream out;
        out << "LabelledTree: node " << i << " has child " << child << ", but children are nodes 1.." << n - 1;
        throw std::invalid_argument(out.str());
      }
      int& child_parent = parent[static_cast<std::size_t>(child)];
      if (child_parent != -1) {
        std::ostringstream out;
        out << "LabelledTree: node " << child << " is a child of both node " << child_parent << " and node " << i;
        throw std::invalid_argument(out.str());
      }
      child_parent = static_cast<int>(i);
    }
  }
  // With one parent each, the nodes not reachable from the root are exactly those on cycles.
  std::vector<bool> reached(n, false);
  std::vector<int> stack{0};
  reached[0] = true;
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    for (int child : tree.children[static_cast<std::size_t>(node)]) {
      reached[static_cast<std::size_t>(child)] = true;
      stack.push_back(child);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!reached[i]) {
      std::ostringstream out;
      out << "LabelledTree: node " << i << " is not reachable from the root (its parents form a cycle)";
      throw std::invalid_argument(out.str());
    }
  }
}

LabelledTree parseBracketTree(const std::string& text) {
  LabelledTree tree;
  std::size_t at = skipSpaces(text, 0);
  if (at == text.size()) {
    rejectBracket("empty input; expected a tree such as {a{b}{c}}");
  }
  // Open nodes from the root down, with the position of each opening brace.
  std::vector<std::pair<int, std::size_t>> open;
  bool expect_node = true;  // The next character must open a node.
  while (true) {
    if (expect_node) {
      if (text[at] != '{') {
        rejectBracket("expected '{' at position " + std::to_string(at) + ", found " + describeChar(text[at]));
      }
      const std::size_t label_begin = at + 1;
      std::size_t label_end = label_begin;
      while (label_end < text.size() && !isBrace(text[label_end])) {
        ++label_end;
      }
      const int node = static_cast<int>(tree.size());
      tree.labels.push_back(text.substr(label_begin, label_end - label_begin));
      tree.children.emplace_back();
      if (!open.empty()) {
        tree.children[static_cast<std::size_t>(open.back().first)].push_back(node);
      }
      open.emplace_back(node, at);
      at = label_end;
      expect_node = false;
      continue;
    }
    // Inside a node, after its label or after one of its children.
    at = skipSpaces(text, at);
    if (at == text.size()) {
      rejectBracket("unbalanced braces: input ends with " + std::to_string(open.size()) +
                    " node(s) unclosed, the innermost opened at position " + std::to_string(open.back().second));
    }
    if (text[at] == '{') {
      expect_node = true;
      continue;
    }
    if (text[at] != '}') {
      rejectBracket("unexpected " + describeChar(text[at]) + " at position " + std::to_string(at) +
                    ": after a child only '{', '}' or whitespace may follow (a label comes right after its '{')");
    }
    const std::size_t root_open = open.back().second;
    open.pop_back();
    ++at;
    if (open.empty()) {
      const std::size_t rest = skipSpaces(text, at);
      if (rest != text.size()) {
        rejectBracket("trailing text at position " + std::to_string(rest) + " after the tree opened at position " +
                      std::to_string(root_open) + " closed (only one root is allowed)");
      }
      return tree;
    }
  }
}

std::string toBracket(const LabelledTree& tree) {
  validateTree(tree);
  for (std::size_t i = 0; i < tree.size(); ++i) {
    const std::string& label = tree.labels[i];
    if (std::any_of(label.begin(), label.end(), isBrace)) {
      throw std::invalid_argument("toBracket: the label of node " + std::to_string(i) + " (\"" + label +
                                  "\") contains a brace, which bracket notation cannot express");
    }
  }
  std::string out;
  // Each frame is a node and how many of its children have been written.
  std::vector<std::pair<int, std::size_t>> stack{{0, 0}};
  out += '{';
  out += tree.labels[0];
  while (!stack.empty()) {
    auto& [node, written] = stack.back();
    const auto& kids = tree.children[static_cast<std::size_t>(node)];
    if (written == kids.size()) {
      out += '}';
      stack.pop_back();
      continue;
    }
    const int child = kids[written];
    ++written;
    out += '{';
    out += tree.labels[static_cast<std::size_t>(child)];
    stack.emplace_back(child, 0);
  }
  return out;
}

LabelledTree bodyTree(const Body& body, BodyTreeLabels labels) {
  LabelledTree tree;
  // Each entry is a module index (-1: an empty slot) and the tree node of its parent (-1: root).
  std::vector<std::pair<int, int>> stack{{0, -1}};
  while (!stack.empty()) {
    const auto [module_index, parent_node] = stack.back();
    stack.pop_back();
    const int node = static_cast<int>(tree.size());
    if (parent_node >= 0) {
      tree.children[static_cast<std::size_t>(parent_node)].push_back(node);
    }
    tree.children.emplace_back();
    if (module_index < 0) {
      tree.labels.emplace_back("e");
      continue;
    }
    const Module& module = body.module(module_index);
    std::vector<int> kids;
    switch (labels) {
      case BodyTreeLabels::kTypeAndRotation:
        tree.labels.push_back(moduleLabel(module));
        kids = module.children;
        break;
      case BodyTreeLabels::kTypeRotationAndSlot:
        tree.labels.push_back(moduleLabel(module));
        if (module.parent >= 0) {
          tree.labels.back() += "@" + slotName(body.module(module.parent).type, module.slot);
        }
        kids = module.children;
        break;
      case BodyTreeLabels::kRevolve2WithEmptySlots:
        tree.labels.emplace_back(revolve2Label(module.type));
        kids = revolve2Children(body, module_index);
        break;
    }
    // Pushed in reverse so that the leftmost child is numbered first (preorder).
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) {
      stack.emplace_back(*it, node);
    }
  }
  return tree;
}

int treeEditDistance(const LabelledTree& a, const LabelledTree& b) {
  validateTree(a);
  validateTree(b);
  std::unordered_map<std::string, int> label_ids;
  const PostorderTree pa = toPostorder(a, label_ids);
  const PostorderTree pb = toPostorder(b, label_ids);
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  // tree_dist[i][j]: distance between the subtrees rooted at postorder nodes i and j.
  // forest_dist[r][c]: distance between the forests of nodes leftmost(i)..r and leftmost(j)..c for
  // the keyroot pair (i, j) in hand; row leftmost(i) - 1 and column leftmost(j) - 1 are empty.
  std::vector<std::vector<int>> tree_dist(n + 1, std::vector<int>(m + 1, 0));
  std::vector<std::vector<int>> forest_dist(n + 1, std::vector<int>(m + 1, 0));
  for (int i : pa.keyroots) {
    for (int j : pb.keyroots) {
      const auto first_r = static_cast<std::size_t>(pa.leftmost[static_cast<std::size_t>(i)]);
      const auto first_c = static_cast<std::size_t>(pb.leftmost[static_cast<std::size_t>(j)]);
      const auto last_r = static_cast<std::size_t>(i);
      const auto last_c = static_cast<std::size_t>(j);
      forest_dist[first_r - 1][first_c - 1] = 0;
      for (std::size_t r = first_r; r <= last_r; ++r) {
        forest_dist[r][first_c - 1] = forest_dist[r - 1][first_c - 1] + 1;
      }
      for (std::size_t c = first_c; c <= last_c; ++c) {
        forest_dist[first_r - 1][c] = forest_dist[first_r - 1][c - 1] + 1;
      }
      for (std::size_t r = first_r; r <= last_r; ++r) {
        const auto leftmost_r = static_cast<std::size_t>(pa.leftmost[r]);
        for (std::size_t c = first_c; c <= last_c; ++c) {
          const auto leftmost_c = static_cast<std::size_t>(pb.leftmost[c]);
          const int delete_cost = forest_dist[r - 1][c] + 1;
          const int insert_cost = forest_dist[r][c - 1] + 1;
          if (leftmost_r == first_r && leftmost_c == first_c) {
            // Both forests are whole trees: match their roots.
            const int relabel_cost = forest_dist[r - 1][c - 1] + (pa.label_ids[r] == pb.label_ids[c] ? 0 : 1);
            forest_dist[r][c] = std::min({delete_cost, insert_cost, relabel_cost});
            tree_dist[r][c] = forest_dist[r][c];
          } else {
            // Match the last trees of the forests as wholes, with their distance from an earlier keyroot pair.
            const int match_cost = forest_dist[leftmost_r - 1][leftmost_c - 1] + tree_dist[r][c];
            forest_dist[r][c] = std::min({delete_cost, insert_cost, match_cost});
          }
        }
      }
    }
  }
  return tree_dist[n][m];
}

int bodyTreeEditDistance(const Body& a, const Body& b, BodyTreeLabels labels) {
  return treeEditDistance(bodyTree(a, labels), bodyTree(b, labels));
}

double morphologicalDiversity(const std::vector<const Body*>& bodies) {
  std::vector<LabelledTree> trees;
  trees.reserve(bodies.size());
  for (const Body* body : bodies) {
    trees.push_back(bodyTree(*body));
  }
  double total = 0.0;
  std::size_t pairs = 0;
  for (std::size_t a = 0; a < trees.size(); ++a) {
    for (std::size_t b = a + 1; b < trees.size(); ++b) {
      total += treeEditDistance(trees[a], trees[b]);
      ++pairs;
    }
  }
  return pairs == 0 ? 0.0 : total / static_cast<double>(pairs);
}

}  // namespace lamarck
