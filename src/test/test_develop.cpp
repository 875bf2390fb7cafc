#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <set>
#include <tuple>

#include "lamarck_core/cppn_genome.hpp"
#include "lamarck_core/develop.hpp"

/// The random stream of this test's own draws (a value no lamarck::RandomPurpose takes).
constexpr std::uint64_t kTestStream = 8;

using lamarck::Body;
using lamarck::CppnConfig;
using lamarck::CppnGenome;
using lamarck::CppnGenomeRecord;
using lamarck::GridPosition;
using lamarck::InnovationDatabase;
using lamarck::ModuleSpec;
using lamarck::ModuleType;
using lamarck::Rng;
using lamarck::RobotConfig;
namespace cppn = lamarck::cppn;

namespace {

constexpr int kCore = 0;
constexpr int kBrick = 1;

std::uint32_t outputNode(int output) { return static_cast<std::uint32_t>(cppn::kNumInputs + output); }

/// A genome with only the fixed nodes and the given links (from input, to output, weight).
CppnGenome handMade(const std::vector<std::tuple<int, int, double>>& links) {
  CppnGenomeRecord r;
  for (std::uint32_t id = 0; id < cppn::kFirstHiddenId; ++id) {
    r.node_ids.push_back(id);
    r.node_kinds.push_back(id == 0 ? 1 : id < 5 ? 0 : 2);
    r.node_activations.push_back(id < 5 ? 4 : 0);
  }
  std::uint32_t innovation = 0;
  for (const auto& [from, to, weight] : links) {
    r.link_innovations.push_back(innovation++);
    r.link_from.push_back(static_cast<std::uint32_t>(from));
    r.link_to.push_back(outputNode(to));
    r.link_weights.push_back(weight);
    r.link_enabled.push_back(1);
  }
  return CppnGenome::fromRecord(r);
}

const lamarck::Module* moduleAt(const Body& body, const GridPosition& cell) {
  for (const auto& m : body.modules()) {
    if (m.grid == cell) {
      return &m;
    }
  }
  return nullptr;
}

}  // namespace

TEST(Develop, ZeroGenomeIsTheCoreAlone) {
  // All outputs tie at tanh(0) = 0; ties go to "empty".
  InnovationDatabase db;
  const Body body = lamarck::developBody(CppnGenome::minimal(db), RobotConfig{}, CppnConfig{});
  EXPECT_EQ(body.size(), 1U);
}

/// Development that visits the core's slots in slot-index order (front, right, back, left).
CppnConfig indexOrder() {
  CppnConfig c;
  c.core_slot_order = {"front", "right", "back", "left"};
  return c;
}

TEST(Develop, AllBricksFillTheGridBreadthFirstAndStopAtTheLimit) {
  // Brick always wins; rotation ties go to 0.
  const CppnGenome g = handMade({{cppn::kInputConstant, cppn::kOutputBrick, 1.0}});
  const std::vector<ModuleSpec> specs = lamarck::developSpecs(g, RobotConfig{}, indexOrder());
  // Worked by hand: the core's four bricks, the front brick's three children, then the right
  // brick (facing -y): front (0,-2), left would be (1,-1), already taken by the front brick's
  // right child, so that branch ends; right (-1,-1). That is ten modules.
  const std::vector<ModuleSpec> expected{
      {kCore, 0, -1, 0}, {kBrick, 0, 0, 0}, {kBrick, 0, 0, 1}, {kBrick, 0, 0, 2}, {kBrick, 0, 0, 3},
      {kBrick, 0, 1, 0}, {kBrick, 0, 1, 1}, {kBrick, 0, 1, 2}, {kBrick, 0, 2, 0}, {kBrick, 0, 2, 2},
  };
  EXPECT_TRUE(specs == expected);
  const Body body = lamarck::developBody(g, RobotConfig{}, indexOrder());
  EXPECT_TRUE(body.specs() == specs);
  EXPECT_EQ(body.module(9).grid, (GridPosition{-1, -1, 0}));
  EXPECT_EQ(body.module(7).grid, (GridPosition{1, -1, 0}));
}

TEST(Develop, TheOriginalCoreSlotOrderGrowsTheLeftBranchFirst) {
  // The default visits the core's slots front, left, back, right. By hand: four bricks on the
  // core, the front brick's three children, then the left brick (facing +y): front (0, 2), left
  // (-1, 1), and its right (1, 1) is taken; ten modules. Results come in slot-index order.
  const CppnGenome g = handMade({{cppn::kInputConstant, cppn::kOutputBrick, 1.0}});
  ASSERT_EQ(CppnConfig{}.core_slot_order, (std::vector<std::string>{"front", "left", "back", "right"}));
  const std::vector<ModuleSpec> specs = lamarck::developSpecs(g, RobotConfig{}, CppnConfig{});
  const std::vector<ModuleSpec> expected{
      {kCore, 0, -1, 0}, {kBrick, 0, 0, 0}, {kBrick, 0, 0, 1}, {kBrick, 0, 0, 2}, {kBrick, 0, 0, 3},
      {kBrick, 0, 1, 0}, {kBrick, 0, 1, 1}, {kBrick, 0, 1, 2}, {kBrick, 0, 4, 0}, {kBrick, 0, 4, 1},
  };
  EXPECT_TRUE(specs == expected);
  const Body body = lamarck::developBody(g, RobotConfig{}, CppnConfig{});
  EXPECT_NE(moduleAt(body, GridPosition{0, 2, 0}), nullptr);
  EXPECT_NE(moduleAt(body, GridPosition{-1, 1, 0}), nullptr);
  EXPECT_EQ(moduleAt(body, GridPosition{0, -2, 0}), nullptr);
  CppnConfig bad;
  bad.core_slot_order = {"front", "front", "back", "right"};
  EXPECT_THROW(lamarck::developSpecs(g, RobotConfig{}, bad), std::invalid_argument);
}

TEST(Develop, LowestOutputChoiceIsTheOriginalsArgmin) {
  // Brick is the highest output and empty ties hinge for the lowest: the first, empty, wins.
  const CppnGenome g = handMade({{cppn::kInputConstant, cppn::kOutputBrick, 1.0}});
  CppnConfig lowest;
  lowest.output_choice = lamarck::OutputChoice::kLowest;
  EXPECT_EQ(lamarck::developBody(g, RobotConfig{}, lowest).size(), 1U);
  // A negative brick output is the lowest: every slot becomes a brick.
  const CppnGenome negative = handMade({{cppn::kInputConstant, cppn::kOutputBrick, -1.0}});
  EXPECT_EQ(lamarck::developBody(negative, RobotConfig{}, lowest).size(), 10U);
  EXPECT_EQ(lamarck::developBody(negative, RobotConfig{}, CppnConfig{}).size(), 1U);
}

TEST(Develop, RespectsMaxModules) {
  const CppnGenome g = handMade({{cppn::kInputConstant, cppn::kOutputBrick, 1.0}});
  for (int limit = 1; limit <= 25; ++limit) {
    RobotConfig robot;
    robot.max_modules = limit;
    const Body body = lamarck::developBody(g, robot, CppnConfig{});
    EXPECT_EQ(static_cast<int>(body.size()), limit);
  }
  RobotConfig robot;
  robot.max_modules = 0;
  EXPECT_THROW(lamarck::developSpecs(g, robot, CppnConfig{}), std::invalid_argument);
}

TEST(Develop, HingesAndRotationFollowTheHighestOutputs) {
  const CppnGenome g =
      handMade({{cppn::kInputConstant, cppn::kOutputHinge, 1.0}, {cppn::kInputConstant, cppn::kOutputRotation90, 1.0}});
  const Body body = lamarck::developBody(g, RobotConfig{}, CppnConfig{});
  EXPECT_EQ(body.size(), 10U);
  EXPECT_EQ(body.count(ModuleType::kHinge), 9);
  for (std::size_t i = 1; i < body.size(); ++i) {
    EXPECT_EQ(body.modules()[i].rotation, 1);
  }
  // A hinge's one slot points straight ahead, whatever its roll: four straight chains.
  for (const auto& m : body.modules()) {
    EXPECT_EQ(m.grid[2], 0);
    if (m.type == ModuleType::kHinge) {
      EXPECT_LE(m.children.size(), 1U);
    }
  }
}

TEST(Develop, AnEmptyCellStaysClaimed) {
  // Empty wins at x = 1, chain length 1 (3x - 2d + 1 = 2 > 1), and loses to the brick (sum 1)
  // at x = 1 with chain length 2 or 3. The core's front cell (1,0,0) is therefore empty at depth
  // 1; the brick at (1,-1,0) (depth 2) later reaches it through its left slot at depth 3, where
  // the CPPN would say brick, but the cell is claimed, so nothing grows there.
  // The CPPN is queried in the original's frame, where the body's x is -y.
  const CppnGenome g = handMade({{cppn::kInputY, cppn::kOutputEmpty, -3.0},
                                 {cppn::kInputChainLength, cppn::kOutputEmpty, -2.0},
                                 {cppn::kInputConstant, cppn::kOutputEmpty, 1.0},
                                 {cppn::kInputConstant, cppn::kOutputBrick, 1.0}});
  EXPECT_GT(g.evaluate(lamarck::cppnInputs(0, -1, 0, 1))[cppn::kOutputEmpty],
            g.evaluate(lamarck::cppnInputs(0, -1, 0, 1))[cppn::kOutputBrick]);
  EXPECT_LT(g.evaluate(lamarck::cppnInputs(0, -1, 0, 3))[cppn::kOutputEmpty],
            g.evaluate(lamarck::cppnInputs(0, -1, 0, 3))[cppn::kOutputBrick]);
  RobotConfig robot;
  robot.max_modules = 20;
  const Body body = lamarck::developBody(g, robot, CppnConfig{});
  EXPECT_EQ(moduleAt(body, GridPosition{1, 0, 0}), nullptr);
  const auto* brick = moduleAt(body, GridPosition{1, -1, 0});
  ASSERT_NE(brick, nullptr);
  EXPECT_EQ(brick->type, ModuleType::kBrick);
  EXPECT_EQ(brick->depth, 2);
  for (int c : brick->children) {
    EXPECT_NE(body.module(c).slot, lamarck::slot::kBrickLeft);
  }
}

TEST(Develop, RandomGenomesGiveValidVariedBodies) {
  const CppnConfig config;
  const RobotConfig robot;
  constexpr int kGenomes = 500;
  std::map<std::size_t, int> sizes;
  int with_hinge = 0;
  int hinges = 0;
  int out_of_plane = 0;
  for (std::uint64_t seed = 0; seed < kGenomes; ++seed) {
    InnovationDatabase db;
    Rng rng(lamarck::deriveSeed(seed, {kTestStream}));
    const CppnGenome g = CppnGenome::random(db, rng, config);
    const std::vector<ModuleSpec> specs = lamarck::developSpecs(g, robot, CppnConfig{});
    Body body = Body::fromSpecs(specs, robot.max_modules);  // throws if invalid
    ASSERT_TRUE(body.specs() == specs) << "development order is not breadth-first by slot";
    ASSERT_GE(body.size(), 1U);
    ASSERT_LE(static_cast<int>(body.size()), robot.max_modules);
    std::set<GridPosition> cells;
    for (const auto& m : body.modules()) {
      EXPECT_TRUE(cells.insert(m.grid).second) << "two modules in one cell, seed " << seed;
      out_of_plane += m.grid[2] != 0 ? 1 : 0;
    }
    ++sizes[body.size()];
    with_hinge += body.count(ModuleType::kHinge) > 0 ? 1 : 0;
    hinges += body.count(ModuleType::kHinge);
  }
  const double share = static_cast<double>(with_hinge) / kGenomes;
  std::cout << "[ stats    ] " << kGenomes << " random genomes: " << 100.0 * share << "% with a hinge, " << hinges
            << " hinges, " << out_of_plane << " modules out of the plane; modules:";
  for (const auto& [size, count] : sizes) {
    std::cout << " " << size << ":" << count;
  }
  std::cout << std::endl;
  RecordProperty("hinge_share_percent", static_cast<int>(100.0 * share + 0.5));
  EXPECT_GE(share, 0.2);
  EXPECT_GE(sizes.size(), 5U) << "too little variety in body size";
}

TEST(Develop, IsDeterministicForAGenome) {
  const CppnConfig config;
  const RobotConfig robot;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    InnovationDatabase db;
    Rng rng(seed);
    CppnGenome g = CppnGenome::random(db, rng, config);
    for (int k = 0; k < 20; ++k) {
      g.mutate(db, rng, config);
    }
    const std::vector<ModuleSpec> first = lamarck::developSpecs(g, robot, CppnConfig{});
    EXPECT_TRUE(lamarck::developSpecs(g, robot, CppnConfig{}) == first);
    // The same genome after a trip through its record develops the same body.
    const CppnGenome copy = CppnGenome::fromRecord(g.toRecord());
    EXPECT_TRUE(lamarck::developBody(copy, robot, CppnConfig{}).specs() == first);
  }
}

TEST(Develop, HingesStraightAboveOrBelowTheCoreAreBuilt) {
  // The original code builds them (and reads their brain genes from its array's core cell);
  // so does development here, for some random genomes.
  lamarck::InnovationDatabase db;
  Rng rng(lamarck::deriveSeed(77, {kTestStream}));
  int above = 0;
  for (int trial = 0; trial < 50000 && above == 0; ++trial) {
    const Body body = lamarck::developBody(CppnGenome::random(db, rng, CppnConfig{}), RobotConfig{}, CppnConfig{});
    for (int h : body.hinges()) {
      const auto& g = body.module(h).grid;
      above += g[0] == 0 && g[1] == 0 ? 1 : 0;
    }
  }
  EXPECT_GT(above, 0);
}
