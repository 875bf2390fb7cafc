#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "lamarck_core/cpg.hpp"
#include "lamarck_core/robot_file.hpp"

using lamarck::Body;
using lamarck::CpgLayout;
using lamarck::CpgNetwork;

namespace {

Body exampleBody(const std::string& name) {
  return Body::fromSpecs(lamarck::loadRobotFile(std::string(LAMARCK_CONFIG_DIR) + "/robots/" + name + ".yaml").modules,
                         10);
}

std::set<std::pair<int, int>> couplingPairs(const CpgLayout& layout) {
  std::set<std::pair<int, int>> pairs;
  for (const auto& c : layout.couplings()) {
    pairs.insert({std::min(c.a, c.b), std::max(c.a, c.b)});
  }
  return pairs;
}

}  // namespace

TEST(Cpg, UncoupledOscillatorTracesUnitSine) {
  // x = y = sqrt(2)/2 at t = 0 gives x(t) = sin(w t + pi/4): amplitude 1.
  const Body body = Body::fromSpecs({{0, 0, -1, 0}, {2, 0, 0, 0}}, 10);
  const CpgLayout layout = CpgLayout::fromBody(body, 2);
  ASSERT_EQ(layout.parameterCount(), 1);
  const double w = 1.0;
  CpgNetwork cpg(layout, {w}, std::sqrt(2.0) / 2.0);
  const double dt = 0.2;
  double peak = 0.0;
  for (int step = 1; step <= 200; ++step) {
    cpg.step(dt);
    const double t = step * dt;
    EXPECT_NEAR(cpg.x(0), std::sin(w * t + M_PI / 4.0), 1e-3) << "t = " << t;
    EXPECT_NEAR(cpg.y(0), std::cos(w * t + M_PI / 4.0), 1e-3) << "t = " << t;
    peak = std::max(peak, std::fabs(cpg.x(0)));
  }
  EXPECT_NEAR(peak, 1.0, 1e-3);
}

TEST(Cpg, CouplingSignsFollowEquationOne) {
  // Two hinges on the core: one coupling w_ab; dx_a/dt = w_a y_a + w_ab x_b, dx_b/dt = w_b y_b - w_ab x_a.
  const Body body = Body::fromSpecs({{0, 0, -1, 0}, {2, 0, 0, 0}, {2, 0, 0, 3}}, 10);
  const CpgLayout layout = CpgLayout::fromBody(body, 2);
  ASSERT_EQ(layout.parameterCount(), 3);
  ASSERT_EQ(layout.couplings().size(), 1U);
  const int a = layout.couplings()[0].a;
  const int b = layout.couplings()[0].b;
  // The hinge at (0, 1) (left) has the larger genotype index than the one at (1, 0).
  EXPECT_EQ(body.module(body.hinges()[static_cast<std::size_t>(a)]).grid, (lamarck::GridPosition{0, 1, 0}));
  const std::vector<double> weights{0.3, -0.8, 1.25};
  CpgNetwork cpg(layout, weights, 0.5);
  const double dt = 1e-6;
  cpg.step(dt);
  const double wa = weights[static_cast<std::size_t>(layout.oscillatorParameters()[static_cast<std::size_t>(a)])];
  const double wb = weights[static_cast<std::size_t>(layout.oscillatorParameters()[static_cast<std::size_t>(b)])];
  const double wab = weights[2];
  EXPECT_NEAR((cpg.x(a) - 0.5) / dt, wa * 0.5 + wab * 0.5, 1e-5);
  EXPECT_NEAR((cpg.x(b) - 0.5) / dt, wb * 0.5 - wab * 0.5, 1e-5);
  EXPECT_NEAR((cpg.y(a) - 0.5) / dt, -wa * 0.5, 1e-5);
}

TEST(Cpg, CouplingPatternOfExamples) {
  // "+": four hinges on the core, each pair two edges apart: all six pairs coupled.
  const CpgLayout plus = CpgLayout::fromBody(exampleBody("plus"), 2);
  EXPECT_EQ(plus.oscillatorCount(), 4);
  EXPECT_EQ(couplingPairs(plus), (std::set<std::pair<int, int>>{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
  EXPECT_EQ(plus.parameterCount(), 10);
  // Snake: hinge, brick, hinge, ...: only consecutive hinges are within distance 2.
  const CpgLayout snake = CpgLayout::fromBody(exampleBody("snake"), 2);
  EXPECT_EQ(snake.oscillatorCount(), 4);
  EXPECT_EQ(couplingPairs(snake), (std::set<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}}));
  // Spider: hips (0..3) pairwise, each hip with its own knee (4..7); a knee and another hip are 3 apart.
  const Body spider_body = exampleBody("spider");
  const CpgLayout spider = CpgLayout::fromBody(spider_body, 2);
  EXPECT_EQ(spider.oscillatorCount(), 8);
  EXPECT_EQ(
      couplingPairs(spider),
      (std::set<std::pair<int, int>>{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}));
  // Tee: three hinges on the core.
  const CpgLayout tee = CpgLayout::fromBody(exampleBody("tee"), 2);
  EXPECT_EQ(couplingPairs(tee), (std::set<std::pair<int, int>>{{0, 1}, {0, 2}, {1, 2}}));
}

TEST(Cpg, HingeOrderAndGridOfPlus) {
  const Body plus = exampleBody("plus");
  ASSERT_EQ(plus.hinges(), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(plus.module(1).grid, (lamarck::GridPosition{1, 0, 0}));
  EXPECT_EQ(plus.module(2).grid, (lamarck::GridPosition{0, -1, 0}));
  EXPECT_EQ(plus.module(3).grid, (lamarck::GridPosition{-1, 0, 0}));
  EXPECT_EQ(plus.module(4).grid, (lamarck::GridPosition{0, 1, 0}));
  EXPECT_EQ(plus.module(5).grid, (lamarck::GridPosition{2, 0, 0}));
  EXPECT_EQ(plus.module(8).grid, (lamarck::GridPosition{0, 2, 0}));
}

TEST(Cpg, HingesSharingACellShareWeights) {
  // core -> hinge (90) -> brick -> left: hinge rising into z above the first brick's cell... build
  // two hinges whose 2D cells coincide: core front hinge at (1,0,0); core front is taken, so use
  // a brick column: core -> brick(front) at (1,0,0) -> hinge rotated... simpler: a hinge at
  // (1,0,0) and, via a rolled brick, a hinge at (2,0,1) and one at (2,0,-1): same 2D cell (2,0).
  const Body body = Body::fromSpecs({{0, 0, -1, 0},
                                     {1, 1, 0, 0},   // brick at (1,0,0), rolled 90 degrees
                                     {2, 0, 1, 1},   // its left slot now points up: hinge at (1,0,1)
                                     {2, 0, 1, 2}},  // right slot points down: hinge at (1,0,-1)
                                    10);
  ASSERT_EQ(body.hinges().size(), 2U);
  EXPECT_EQ(body.module(body.hinges()[0]).grid[2], 1);
  EXPECT_EQ(body.module(body.hinges()[1]).grid[2], -1);
  const CpgLayout layout = CpgLayout::fromBody(body, 2, lamarck::StackedHinges::kShared);
  // One shared internal weight, one coupling at slot 13 (0, 0).
  EXPECT_EQ(layout.parameterCount(), 2);
  EXPECT_EQ(layout.oscillatorParameters(), (std::vector<int>{0, 0}));
  ASSERT_EQ(layout.couplings().size(), 1U);
  EXPECT_EQ(layout.parameterKeys()[1].slot, 13);
  // Separate (the original code): each hinge its own internal weight at the same location.
  const CpgLayout separate = CpgLayout::fromBody(body, 2, lamarck::StackedHinges::kSeparate);
  EXPECT_EQ(separate.parameterCount(), 3);
  EXPECT_EQ(separate.oscillatorParameters(), (std::vector<int>{0, 1}));
  EXPECT_EQ(separate.parameterKeys()[0], separate.parameterKeys()[1]);
  EXPECT_EQ(separate.parameterKeys()[2].slot, 13);
}

TEST(Cpg, RejectsBadWeightVectors) {
  const CpgLayout layout = CpgLayout::fromBody(exampleBody("plus"), 2);
  EXPECT_NE(lamarck::checkWeights(layout, std::vector<double>(9, 0.0)).find("has 9 values but"), std::string::npos);
  std::vector<double> nan_weights(10, 0.0);
  nan_weights[4] = std::nan("");
  EXPECT_NE(lamarck::checkWeights(layout, nan_weights).find("weight 4 is not finite"), std::string::npos);
  nan_weights[4] = INFINITY;
  EXPECT_FALSE(lamarck::checkWeights(layout, nan_weights).empty());
  EXPECT_THROW(CpgNetwork(layout, std::vector<double>(3, 0.0), 0.7), std::invalid_argument);
}
