// Tests of the brain genotype and its reversible mapping (brain_genotype.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "lamarck_core/body.hpp"
#include "lamarck_core/brain_genotype.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/cpg.hpp"
#include "lamarck_core/random.hpp"

/// The random stream of this test's own draws (a value no lamarck::RandomPurpose takes).
constexpr std::uint64_t kTestStream = 8;

using lamarck::Body;
using lamarck::BrainConfig;
using lamarck::BrainGenotype;
using lamarck::BrainSlotKey;
using lamarck::CpgLayout;
using lamarck::ModuleSpec;
using lamarck::ModuleType;
using lamarck::Rng;

namespace {

constexpr int kCore = 0;
constexpr int kBrick = 1;
constexpr int kHinge = 2;

int neighbourDistance() { return lamarck::CpgConfig{}.neighbour_distance; }
int maxModules() { return lamarck::RobotConfig{}.max_modules; }

std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

bool bitIdentical(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (bits(a[i]) != bits(b[i])) {
      return false;
    }
  }
  return true;
}

/// The "+" robot: hinges at the four core slots, a brick after each hinge.
Body plusRobot() {
  return Body::fromSpecs({{kCore, 0, -1, 0},
                          {kHinge, 0, 0, 0},
                          {kHinge, 0, 0, 1},
                          {kHinge, 0, 0, 2},
                          {kHinge, 0, 0, 3},
                          {kBrick, 0, 1, 0},
                          {kBrick, 0, 2, 0},
                          {kBrick, 0, 3, 0},
                          {kBrick, 0, 4, 0}},
                         maxModules());
}

/// A body that rises into z: a rolled hinge turns the next brick's left slot upwards, where two
/// hinges stack at the 2D cell (2, 0) (and the brick below them is there too).
Body stackedRobot() {
  return Body::fromSpecs({{kCore, 0, -1, 0},
                          {kHinge, 1, 0, 0},   // (1, 0, 0), rolled
                          {kBrick, 0, 1, 0},   // (2, 0, 0)
                          {kHinge, 0, 2, 1},   // (2, 0, 1): the left slot points up
                          {kHinge, 0, 3, 0},   // (2, 0, 2)
                          {kHinge, 0, 0, 3}},  // (0, 1, 0)
                         maxModules());
}

/// A random body of 1..10 modules grown like a development: random parent with a free slot,
/// random type (brick or hinge) and rotation; a module whose 3D cell is taken is not placed
/// (Body::fromSpecs rejects it).
Body randomBody(Rng& rng) {
  const int target = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(maxModules())));
  std::vector<ModuleSpec> specs{{kCore, 0, -1, 0}};
  Body body = Body::fromSpecs(specs, maxModules());
  for (int attempt = 0; attempt < 200 && static_cast<int>(specs.size()) < target; ++attempt) {
    const auto parent = static_cast<int>(rng.below(specs.size()));
    const int parent_type = specs[static_cast<std::size_t>(parent)].type;
    const auto slot = static_cast<int>(
        rng.below(static_cast<std::uint64_t>(lamarck::slotCount(static_cast<ModuleType>(parent_type)))));
    bool taken = false;
    for (const ModuleSpec& s : specs) {
      taken = taken || (s.parent == parent && s.slot == slot);
    }
    if (taken) {
      continue;
    }
    ModuleSpec child{rng.bernoulli(0.55) ? kHinge : kBrick, static_cast<int>(rng.below(2)), parent, slot};
    std::vector<ModuleSpec> trial = specs;
    trial.push_back(child);
    try {
      body = Body::fromSpecs(trial, maxModules());  // rejects a module whose 3D cell is taken
      specs = trial;
    } catch (const std::invalid_argument&) {
    }
  }
  return body;
}

bool hasHingeAtCentre(const Body& body) {
  for (int h : body.hinges()) {
    if (body.module(h).grid[0] == 0 && body.module(h).grid[1] == 0) {
      return true;
    }
  }
  return false;
}

}  // namespace

TEST(BrainGenotype, SizesForThePaperGrid) {
  const BrainConfig config;
  ASSERT_EQ(config.grid_size, 21);
  const BrainGenotype g(config.grid_size);
  // 441 cells: the paper's 440 and the core's own, for a hinge straight above or below the core.
  EXPECT_EQ(g.cellCount(), 441);
  EXPECT_EQ(BrainGenotype::kSlotsPerCell, 14);
  EXPECT_EQ(g.values().size(), 441U * 14U);
  EXPECT_EQ(g.halfExtent(), 10);
  Rng rng(1);
  EXPECT_EQ(BrainGenotype::random(config, rng).values().size(), 6174U);
}

TEST(BrainGenotype, RowsCoverEveryCellExactlyOnce) {
  for (int grid : {3, 5, 21}) {
    const BrainGenotype g(grid);
    const int h = grid / 2;
    std::set<int> rows;
    for (int y = -h; y <= h; ++y) {
      for (int x = -h; x <= h; ++x) {
        EXPECT_EQ(g.cellIndex(x, y), x + grid * y + (grid * grid) / 2);
        const int row = g.rowOf(x, y);
        EXPECT_GE(row, 0);
        EXPECT_LT(row, g.cellCount());
        rows.insert(row);
      }
    }
    EXPECT_EQ(static_cast<int>(rows.size()), grid * grid) << "grid " << grid;
  }
  const BrainGenotype g(21);
  EXPECT_EQ(g.rowOf(-10, -10), 0);
  EXPECT_EQ(g.rowOf(10, 10), 440);
  EXPECT_EQ(g.rowOf(-1, 0), 219);
  EXPECT_EQ(g.rowOf(0, 0), 220);  // the core's cell
  EXPECT_EQ(g.rowOf(1, 0), 221);
  EXPECT_EQ(g.rowOf(0, -1), 199);
  EXPECT_EQ(g.rowOf(0, 1), 241);
}

TEST(BrainGenotype, RowOfRejectsCellsOutsideTheGrid) {
  const BrainGenotype g(21);
  for (const auto& cell : std::vector<std::array<int, 2>>{{11, 0}, {-11, 0}, {0, 11}, {0, -11}, {30, -30}}) {
    try {
      g.rowOf(cell[0], cell[1]);
      FAIL() << "cell outside the grid accepted";
    } catch (const std::out_of_range& e) {
      EXPECT_NE(std::string(e.what()).find("outside the 21 x 21 grid"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(g.flatIndex(BrainSlotKey{1, 0, 14}), std::out_of_range);
  EXPECT_THROW(g.flatIndex(BrainSlotKey{1, 0, -1}), std::out_of_range);
  EXPECT_THROW(g.at(441, 0), std::out_of_range);
}

TEST(BrainGenotype, ConstructionValidates) {
  EXPECT_THROW(BrainGenotype(22), std::invalid_argument);
  EXPECT_THROW(BrainGenotype(1), std::invalid_argument);
  EXPECT_THROW(BrainGenotype(21, std::vector<double>(6173, 0.0)), std::invalid_argument);
  std::vector<double> values(6174, 0.5);
  const BrainGenotype ok(21, values);
  EXPECT_EQ(ok.values(), values);
  values[17] = std::nan("");
  EXPECT_THROW(BrainGenotype(21, values), std::invalid_argument);
  values[17] = INFINITY;
  EXPECT_THROW(BrainGenotype(21, values), std::invalid_argument);
  try {
    BrainGenotype(21, std::vector<double>(10, 0.0));
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("441 cells x 14 = 6174"), std::string::npos) << e.what();
  }
}

TEST(BrainGenotype, EqualityAndSeededDraws) {
  const BrainConfig config;
  Rng a(42);
  Rng b(42);
  Rng c(43);
  const BrainGenotype ga = BrainGenotype::random(config, a);
  const BrainGenotype gb = BrainGenotype::random(config, b);
  const BrainGenotype gc = BrainGenotype::random(config, c);
  EXPECT_TRUE(ga == gb);
  EXPECT_TRUE(bitIdentical(ga.values(), gb.values()));
  EXPECT_TRUE(ga != gc);
  EXPECT_EQ(BrainGenotype(21, ga.values()), ga);
  EXPECT_NE(BrainGenotype(21), ga);
}

// The "+" robot: every weight's cell, row and slot against the hand-derived table of
// docs/brain_mapping.md. Hinges in breadth-first order: 0 front (1,0), 1 right (0,-1),
// 2 back (-1,0), 3 left (0,1); all four are within tree distance 2 of each other (via the core).
TEST(BrainGenotype, PlusRobotMatchesTheHandDerivedTable) {
  const Body body = plusRobot();
  const CpgLayout layout = CpgLayout::fromBody(body, neighbourDistance());
  struct Row {
    int x, y, index, row, slot, dx, dy;
  };
  // weight index -> cell (x, y), cell index, array row, slot, relative offset (dx, dy)
  const std::vector<Row> table{{1, 0, 221, 221, 0, 0, 0},     // 0: w of hinge 0 at (1,0)
                               {0, -1, 199, 199, 0, 0, 0},    // 1: w of hinge 1 at (0,-1)
                               {-1, 0, 219, 219, 0, 0, 0},    // 2: w of hinge 2 at (-1,0)
                               {0, 1, 241, 241, 0, 0, 0},     // 3: w of hinge 3 at (0,1)
                               {1, 0, 221, 221, 5, -1, -1},   // 4: coupling hinges 0-1, at (1,0) to (0,-1)
                               {1, 0, 221, 221, 11, -2, 0},   // 5: coupling hinges 0-2, at (1,0) to (-1,0)
                               {0, 1, 241, 241, 8, 1, -1},    // 6: coupling hinges 0-3, at (0,1) to (1,0)
                               {-1, 0, 219, 219, 8, 1, -1},   // 7: coupling hinges 1-2, at (-1,0) to (0,-1)
                               {0, 1, 241, 241, 12, 0, -2},   // 8: coupling hinges 1-3, at (0,1) to (0,-1)
                               {0, 1, 241, 241, 5, -1, -1}};  // 9: coupling hinges 2-3, at (0,1) to (-1,0)
  ASSERT_EQ(layout.parameterCount(), 10);
  ASSERT_EQ(layout.oscillatorCount(), 4);
  const BrainGenotype g(21);
  for (std::size_t p = 0; p < table.size(); ++p) {
    const Row& want = table[p];
    const BrainSlotKey& key = layout.parameterKeys()[p];
    EXPECT_EQ(key.x, want.x) << "weight " << p;
    EXPECT_EQ(key.y, want.y) << "weight " << p;
    EXPECT_EQ(key.slot, want.slot) << "weight " << p;
    EXPECT_EQ(g.cellIndex(key.x, key.y), want.index) << "weight " << p;
    EXPECT_EQ(g.rowOf(key.x, key.y), want.row) << "weight " << p;
    if (want.slot > 0) {
      EXPECT_EQ(lamarck::kNeighbourOffsets[static_cast<std::size_t>(want.slot - 1)][0], want.dx) << "weight " << p;
      EXPECT_EQ(lamarck::kNeighbourOffsets[static_cast<std::size_t>(want.slot - 1)][1], want.dy) << "weight " << p;
    }
  }
  // The couplings: a is the hinge at the anchor cell, b the other one.
  const std::vector<std::array<int, 2>> couplings{{0, 1}, {0, 2}, {3, 0}, {2, 1}, {3, 1}, {3, 2}};
  ASSERT_EQ(layout.couplings().size(), couplings.size());
  for (std::size_t c = 0; c < couplings.size(); ++c) {
    EXPECT_EQ(layout.couplings()[c].a, couplings[c][0]) << "coupling " << c;
    EXPECT_EQ(layout.couplings()[c].b, couplings[c][1]) << "coupling " << c;
    EXPECT_EQ(layout.couplingParameters()[c], static_cast<int>(c) + 4);
  }
  // Reading a genotype whose gene (row, slot) holds row * 100 + slot gives the table back.
  std::vector<double> coded(6174);
  for (std::size_t i = 0; i < coded.size(); ++i) {
    coded[i] = static_cast<double>((i / 14) * 100 + i % 14);
  }
  const std::vector<double> w = BrainGenotype(21, coded).read(layout);
  for (std::size_t p = 0; p < table.size(); ++p) {
    EXPECT_EQ(w[p], table[p].row * 100 + table[p].slot) << "weight " << p;
  }
}

TEST(BrainGenotype, SeparateStackedHingesReadOneGeneAndTheLastWriteWins) {
  // The original code: each stacked hinge its own entry of the weight vector, both read from
  // their cell's slot 0, and the later entry is the one written back.
  const Body body = stackedRobot();
  const CpgLayout layout = CpgLayout::fromBody(body, neighbourDistance(), lamarck::StackedHinges::kSeparate);
  ASSERT_EQ(layout.oscillatorCount(), 4);
  const int p2 = layout.oscillatorParameters()[2];
  const int p3 = layout.oscillatorParameters()[3];
  EXPECT_NE(p2, p3);
  EXPECT_EQ(layout.parameterKeys()[static_cast<std::size_t>(p2)], layout.parameterKeys()[static_cast<std::size_t>(p3)]);
  Rng rng(6);
  BrainGenotype g = BrainGenotype::random(BrainConfig{}, rng);
  const std::vector<double> read = g.read(layout);
  EXPECT_EQ(read[static_cast<std::size_t>(p2)], read[static_cast<std::size_t>(p3)]);
  std::vector<double> learned(read.size());
  for (std::size_t p = 0; p < learned.size(); ++p) {
    learned[p] = static_cast<double>(p) + 0.5;
  }
  g.writeBack(layout, learned);
  EXPECT_EQ(g.at(layout.parameterKeys()[static_cast<std::size_t>(p2)]),
            learned[static_cast<std::size_t>(std::max(p2, p3))]);
}

TEST(BrainGenotype, StackedHingesShareTheirCellAndUseTheSameCellSlot) {
  const Body body = stackedRobot();
  const CpgLayout layout = CpgLayout::fromBody(body, neighbourDistance(), lamarck::StackedHinges::kShared);
  ASSERT_EQ(layout.oscillatorCount(), 4);
  // Hinges (breadth-first): (1,0,0), (0,1,0), (2,0,1), (2,0,2). The two at (2,0) share w_i.
  EXPECT_EQ(layout.oscillatorParameters()[2], layout.oscillatorParameters()[3]);
  bool same_cell_slot = false;
  for (const BrainSlotKey& key : layout.parameterKeys()) {
    same_cell_slot = same_cell_slot || (key.x == 2 && key.y == 0 && key.slot == 13);
  }
  EXPECT_TRUE(same_cell_slot);
  Rng rng(5);
  BrainGenotype g = BrainGenotype::random(BrainConfig{}, rng);
  std::vector<double> w(static_cast<std::size_t>(layout.parameterCount()));
  for (double& v : w) {
    v = rng.normal();
  }
  g.writeBack(layout, w);
  EXPECT_TRUE(bitIdentical(g.read(layout), w));
  EXPECT_EQ(g.at(BrainSlotKey{2, 0, 13}), w[static_cast<std::size_t>(layout.couplingParameters().back())]);
}

TEST(BrainGenotype, HingeAboveTheCoreReadsTheCoresCell) {
  // A hinge stacked above the core has 2D cell (0, 0): its genes are the core cell's (row 220),
  // as the original code reads its array's core cell.
  const Body body = Body::fromSpecs({{kCore, 0, -1, 0},
                                     {kHinge, 1, 0, 0},   // (1,0,0), rolled
                                     {kBrick, 0, 1, 0},   // (2,0,0)
                                     {kBrick, 0, 2, 1},   // (2,0,1)
                                     {kBrick, 0, 3, 1},   // turns back over the core
                                     {kHinge, 0, 4, 0}},  // (0,0,1)
                                    maxModules());
  ASSERT_TRUE(hasHingeAtCentre(body));
  const CpgLayout layout = CpgLayout::fromBody(body, neighbourDistance());
  Rng rng(9);
  BrainGenotype g = BrainGenotype::random(BrainConfig{}, rng);
  const std::vector<double> w = g.read(layout);
  EXPECT_EQ(w[1], g.at(220, 0));
  std::vector<double> learned(w.size(), 1.5);
  g.writeBack(layout, learned);
  EXPECT_EQ(g.at(220, 0), 1.5);
  EXPECT_EQ(g.read(layout), learned);
}

TEST(BrainGenotype, WriteBackRejectsBadVectorsAndWritesNothing) {
  const CpgLayout layout = CpgLayout::fromBody(plusRobot(), neighbourDistance());
  Rng rng(3);
  BrainGenotype g = BrainGenotype::random(BrainConfig{}, rng);
  const BrainGenotype before = g;
  EXPECT_THROW(g.writeBack(layout, std::vector<double>(9, 1.0)), std::invalid_argument);
  EXPECT_THROW(g.writeBack(layout, std::vector<double>(11, 1.0)), std::invalid_argument);
  std::vector<double> w(10, 1.0);
  w[3] = std::nan("");
  EXPECT_THROW(g.writeBack(layout, w), std::invalid_argument);
  EXPECT_EQ(g, before);
}

// The reversible mapping over many random bodies: writeBack then read is the identity (bit for
// bit), no other gene changes, and the locations agree with the rule "internal weight at the
// hinge's cell, slot 0; a coupling at the cell of larger index, at the slot of the other cell's
// relative position".
TEST(BrainGenotype, WriteBackThenReadIsExactOverRandomBodies) {
  Rng rng(lamarck::deriveSeed(2024, {kTestStream}));
  const BrainConfig config;
  int bodies = 0;
  int with_hinges = 0;
  int stacked = 0;
  int at_centre = 0;
  int max_params = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Body body = randomBody(rng);
    ++bodies;
    const CpgLayout layout = CpgLayout::fromBody(body, neighbourDistance(), lamarck::StackedHinges::kShared);
    BrainGenotype g = BrainGenotype::random(config, rng);
    const BrainGenotype before = g;
    std::vector<double> w(static_cast<std::size_t>(layout.parameterCount()));
    for (double& v : w) {
      v = rng.normal(0.0, 2.0);
    }
    at_centre += hasHingeAtCentre(body) ? 1 : 0;
    with_hinges += body.hinges().empty() ? 0 : 1;
    max_params = std::max(max_params, layout.parameterCount());
    ASSERT_EQ(g.read(layout).size(), static_cast<std::size_t>(layout.parameterCount()));
    g.writeBack(layout, w);
    ASSERT_TRUE(bitIdentical(g.read(layout), w)) << "trial " << trial;
    ASSERT_EQ(g.values().size(), 6174U);
    ASSERT_EQ(g.cellCount(), 441);

    // The locations the body uses, each once.
    std::set<std::size_t> used;
    for (const BrainSlotKey& key : layout.parameterKeys()) {
      used.insert(g.flatIndex(key));
    }
    ASSERT_EQ(used.size(), static_cast<std::size_t>(layout.parameterCount()));
    for (std::size_t i = 0; i < g.values().size(); ++i) {
      if (used.count(i) == 0) {
        ASSERT_EQ(bits(g.values()[i]), bits(before.values()[i])) << "trial " << trial << " gene " << i;
      }
    }

    // Independent check of the location rule.
    const std::vector<int>& hinges = body.hinges();
    for (std::size_t o = 0; o < hinges.size(); ++o) {
      const auto& cell = body.module(hinges[o]).grid;
      const BrainSlotKey& key = layout.parameterKeys()[static_cast<std::size_t>(layout.oscillatorParameters()[o])];
      EXPECT_EQ(key, (BrainSlotKey{cell[0], cell[1], 0}));
    }
    for (std::size_t c = 0; c < layout.couplings().size(); ++c) {
      const auto& ca = body.module(hinges[static_cast<std::size_t>(layout.couplings()[c].a)]).grid;
      const auto& cb = body.module(hinges[static_cast<std::size_t>(layout.couplings()[c].b)]).grid;
      const BrainSlotKey& key = layout.parameterKeys()[static_cast<std::size_t>(layout.couplingParameters()[c])];
      const bool a_is_anchor = g.cellIndex(ca[0], ca[1]) >= g.cellIndex(cb[0], cb[1]);
      const auto& anchor = a_is_anchor ? ca : cb;
      const auto& other = a_is_anchor ? cb : ca;
      EXPECT_EQ(key.x, anchor[0]);
      EXPECT_EQ(key.y, anchor[1]);
      EXPECT_EQ(key.slot, lamarck::neighbourSlot(other[0] - anchor[0], other[1] - anchor[1]));
      if (ca[0] == cb[0] && ca[1] == cb[1]) {
        EXPECT_EQ(key.slot, 13);
      }
    }
    bool shares = false;
    for (std::size_t o = 0; o < hinges.size(); ++o) {
      for (std::size_t q = o + 1; q < hinges.size(); ++q) {
        const auto& go = body.module(hinges[o]).grid;
        const auto& gq = body.module(hinges[q]).grid;
        shares = shares || (go[0] == gq[0] && go[1] == gq[1]);
      }
    }
    stacked += shares ? 1 : 0;
  }
  // The sample must contain what it is meant to test.
  EXPECT_GT(with_hinges, 2000);
  EXPECT_GE(stacked, 30) << "too few bodies with two hinges in one 2D cell";
  EXPECT_GE(max_params, 15);
  std::cout << "random bodies: " << bodies << ", with hinges: " << with_hinges
            << ", with two hinges in one 2D cell: " << stacked << ", with a hinge at 2D cell (0,0): " << at_centre
            << ", largest weight vector: " << max_params << "\n";
}

TEST(BrainGenotype, RandomInitialisationStatistics) {
  const BrainConfig config;
  for (std::uint64_t seed : {1U, 2U, 3U}) {
    Rng rng(seed);
    const BrainGenotype g = BrainGenotype::random(config, rng);
    double sum = 0.0;
    double sum2 = 0.0;
    for (double v : g.values()) {
      sum += v;
      sum2 += v * v;
    }
    const double n = static_cast<double>(g.values().size());
    const double mean = sum / n;
    const double sd = std::sqrt(sum2 / n - mean * mean);
    // Standard error of the mean 1/sqrt(6160) = 0.013; of the sd about 0.009.
    EXPECT_NEAR(mean, 0.0, 0.06) << "seed " << seed;
    EXPECT_NEAR(sd, config.init_sigma, 0.045) << "seed " << seed;
  }
  BrainConfig wide = config;
  wide.init_sigma = 3.0;
  Rng rng(4);
  const BrainGenotype g = BrainGenotype::random(wide, rng);
  double sum2 = 0.0;
  for (double v : g.values()) {
    sum2 += v * v;
  }
  EXPECT_NEAR(std::sqrt(sum2 / 6160.0), 3.0, 0.14);
}

TEST(BrainGenotype, MutationStatistics) {
  const BrainConfig config;
  for (std::uint64_t seed : {11U, 12U, 13U}) {
    Rng init(seed);
    const BrainGenotype parent = BrainGenotype::random(config, init);
    BrainGenotype child = parent;
    Rng rng(seed + 100);
    child.mutate(config, rng);
    int changed = 0;
    double sum = 0.0;
    double sum2 = 0.0;
    for (std::size_t i = 0; i < parent.values().size(); ++i) {
      const double delta = child.values()[i] - parent.values()[i];
      if (child.values()[i] != parent.values()[i]) {
        ++changed;
        sum += delta;
        sum2 += delta * delta;
      }
    }
    const double fraction = changed / 6160.0;
    // Binomial(6160, 0.8): standard deviation of the fraction 0.0051.
    EXPECT_NEAR(fraction, config.mutation_probability, 0.025) << "seed " << seed;
    const double mean = sum / changed;
    const double sd = std::sqrt(sum2 / changed - mean * mean);
    EXPECT_NEAR(mean, 0.0, 0.03) << "seed " << seed;  // standard error 0.5 / sqrt(4928) = 0.007
    EXPECT_NEAR(sd, config.mutation_sigma, 0.025) << "seed " << seed;
  }
  // Probability 0 changes nothing; probability 1 changes every gene.
  BrainConfig never = config;
  never.mutation_probability = 0.0;
  Rng a(1);
  BrainGenotype g = BrainGenotype::random(config, a);
  const BrainGenotype before = g;
  g.mutate(never, a);
  EXPECT_EQ(g, before);
  BrainConfig always = config;
  always.mutation_probability = 1.0;
  g.mutate(always, a);
  for (std::size_t i = 0; i < g.values().size(); ++i) {
    EXPECT_NE(g.values()[i], before.values()[i]);
  }
  // Mutation is seeded.
  BrainGenotype m1 = before;
  BrainGenotype m2 = before;
  Rng r1(77);
  Rng r2(77);
  m1.mutate(config, r1);
  m2.mutate(config, r2);
  EXPECT_TRUE(bitIdentical(m1.values(), m2.values()));
  // Bad configs.
  BrainConfig bad = config;
  bad.mutation_probability = 1.5;
  EXPECT_THROW(g.mutate(bad, a), std::invalid_argument);
  bad = config;
  bad.grid_size = 23;
  EXPECT_THROW(g.mutate(bad, a), std::invalid_argument);
}
