// What requests and runs cost in physics steps: the sizes the servers' limits are checked against.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <limits>

#include "lamarck_core/request_cost.hpp"
#include "lamarck_core/robot_file.hpp"

namespace {

lamarck::Config paperConfig() { return lamarck::loadConfig(std::string(LAMARCK_CONFIG_DIR) + "/paper.yaml"); }

}  // namespace

TEST(RequestCost, StepsPerEvaluationIsTheDurationOverTheTimestepRoundedUp) {
  EXPECT_EQ(lamarck::stepsPerEvaluation(40.0, 0.0005), 80000.0);
  EXPECT_EQ(lamarck::stepsPerEvaluation(1.0, 0.3), 4.0);  // 3.33 steps: the last one is taken whole
  EXPECT_EQ(lamarck::stepsPerEvaluation(2.0, 1e-9), 2e9);
  EXPECT_EQ(lamarck::stepsPerEvaluation(0.0, 0.001), 0.0);
}

TEST(RequestCost, PaperLearningAndRun) {
  const lamarck::Config paper = paperConfig();
  // 10 + 9 x 30 = 280 RevDE evaluations, and one more that records the best brain's motion.
  EXPECT_EQ(lamarck::learningEvaluations(paper.revde, false), 280.0);
  EXPECT_EQ(lamarck::learningEvaluations(paper.revde, true), 281.0);
  EXPECT_EQ(lamarck::learningSteps(paper, paper.task.duration, true), 281.0 * 80000.0);
  // 50 + 29 x 25 = 775 bodies, each learned with 281 evaluations (motion_rate 25 Hz).
  EXPECT_EQ(lamarck::runEvaluations(paper), 775.0 * 281.0);
}

TEST(RequestCost, AbsurdSettingsGiveLargeNumbersNotOverflows) {
  lamarck::RevdeConfig revde;
  revde.iterations = INT_MAX;
  revde.population = INT_MAX;
  const double evaluations = lamarck::learningEvaluations(revde, true);
  EXPECT_TRUE(std::isfinite(evaluations));
  EXPECT_GT(evaluations, 1e18);
  lamarck::RevdeConfig empty;
  empty.population = 0;
  EXPECT_THROW(lamarck::learningEvaluations(empty, false), std::invalid_argument);
}

TEST(RequestCost, TheRefusalNamesWhatTheLimitAndTheParameter) {
  EXPECT_EQ(lamarck::checkStepLimit(1e8, 1e8, "the request", "~max_steps"), "");
  const std::string refusal = lamarck::checkStepLimit(2e9, 1e8, "the request", "~max_steps");
  EXPECT_NE(refusal.find("the request takes 2e+09 physics steps"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("at most 1e+08"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("(~max_steps)"), std::string::npos) << refusal;
  // A cost that is not a number is never within a limit.
  EXPECT_NE(lamarck::checkStepLimit(std::numeric_limits<double>::quiet_NaN(), 1e8, "x", "~y"), "");
}

TEST(RequestCost, StepsPerSecondAreMeasured) {
  const lamarck::Config paper = paperConfig();
  const lamarck::RobotFile spider = lamarck::loadRobotFile(std::string(LAMARCK_CONFIG_DIR) + "/robots/spider.yaml");
  const double rate =
      lamarck::measureStepsPerSecond(lamarck::Body::fromSpecs(spider.modules, 10), spider.brain, paper, 0.5);
  EXPECT_GT(rate, 0.0);
  EXPECT_TRUE(std::isfinite(rate));
}
