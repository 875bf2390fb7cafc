#include <gtest/gtest.h>

#include "lamarck_core/body.hpp"

using lamarck::Body;
using lamarck::ModuleSpec;

namespace {

constexpr int kCore = 0;
constexpr int kBrick = 1;
constexpr int kHinge = 2;

std::string rejection(const std::vector<ModuleSpec>& specs, int max_modules = 10) {
  try {
    Body::fromSpecs(specs, max_modules);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(BodyValidation, AcceptsCoreAlone) {
  const Body body = Body::fromSpecs({{kCore, 0, -1, 0}}, 10);
  EXPECT_EQ(body.size(), 1U);
  EXPECT_TRUE(body.hinges().empty());
}

TEST(BodyValidation, RejectsEmptyBody) { EXPECT_NE(rejection({}).find("no modules"), std::string::npos); }

TEST(BodyValidation, RejectsMissingCore) {
  EXPECT_NE(rejection({{kBrick, 0, -1, 0}}).find("only the core may be the root"), std::string::npos);
}

TEST(BodyValidation, RejectsTwoCores) {
  EXPECT_NE(rejection({{kCore, 0, -1, 0}, {kCore, 0, 0, 1}}).find("both cores"), std::string::npos);
}

TEST(BodyValidation, RejectsCoreWithParent) {
  EXPECT_NE(rejection({{kBrick, 0, 1, 0}, {kCore, 0, 0, 0}}).find("must be the root"), std::string::npos);
}

TEST(BodyValidation, RejectsUnknownModuleType) {
  const std::string message = rejection({{kCore, 0, -1, 0}, {7, 0, 0, 0}});
  EXPECT_NE(message.find("unknown module type 7"), std::string::npos) << message;
}

TEST(BodyValidation, RejectsBadRotation) {
  EXPECT_NE(rejection({{kCore, 0, -1, 0}, {kHinge, 2, 0, 0}}).find("rotation 2"), std::string::npos);
}

TEST(BodyValidation, RejectsSlotUsedTwice) {
  const std::string message = rejection({{kCore, 0, -1, 0}, {kHinge, 0, 0, 1}, {kBrick, 0, 0, 1}});
  EXPECT_NE(message.find("used twice"), std::string::npos) << message;
}

TEST(BodyValidation, RejectsSlotThatDoesNotExist) {
  // A hinge has one slot (0); a brick three (0..2); the core four (0..3).
  EXPECT_NE(rejection({{kCore, 0, -1, 0}, {kHinge, 0, 0, 0}, {kBrick, 0, 1, 1}}).find("slots 0..0"), std::string::npos);
  EXPECT_NE(rejection({{kCore, 0, -1, 0}, {kBrick, 0, 0, 0}, {kBrick, 0, 1, 3}}).find("slots 0..2"), std::string::npos);
  EXPECT_NE(rejection({{kCore, 0, -1, 0}, {kBrick, 0, 0, 4}}).find("slots 0..3"), std::string::npos);
}

TEST(BodyValidation, RejectsMissingParent) {
  EXPECT_NE(rejection({{kCore, 0, -1, 0}, {kBrick, 0, 5, 0}}).find("does not exist"), std::string::npos);
}

TEST(BodyValidation, RejectsCycles) {
  const std::string message = rejection({{kCore, 0, -1, 0}, {kBrick, 0, 2, 0}, {kBrick, 0, 1, 0}});
  EXPECT_NE(message.find("cycle"), std::string::npos) << message;
  EXPECT_NE(rejection({{kCore, 0, -1, 0}, {kBrick, 0, 1, 0}}).find("its own parent"), std::string::npos);
}

TEST(BodyValidation, RejectsTooManyModules) {
  std::vector<ModuleSpec> chain{{kCore, 0, -1, 0}};
  for (int i = 1; i < 11; ++i) {
    chain.push_back({kBrick, 0, i - 1, 0});
  }
  const std::string message = rejection(chain, 10);
  EXPECT_NE(message.find("11 modules, more than the limit of 10"), std::string::npos) << message;
  chain.pop_back();
  EXPECT_EQ(rejection(chain, 10), "");
}

TEST(BodyGrid, ReordersBreadthFirstAndPlacesModules) {
  // Given depth-first: core, hinge(front), brick(after hinge), brick(left of core).
  const Body body = Body::fromSpecs({{kCore, 0, -1, 0}, {kHinge, 0, 0, 0}, {kBrick, 0, 1, 0}, {kBrick, 0, 0, 3}}, 10);
  ASSERT_EQ(body.size(), 4U);
  EXPECT_EQ(body.module(1).type, lamarck::ModuleType::kHinge);
  EXPECT_EQ(body.module(2).type, lamarck::ModuleType::kBrick);
  EXPECT_EQ(body.module(2).parent, 0);
  EXPECT_EQ(body.module(3).parent, 1);
  EXPECT_EQ(body.module(1).grid, (lamarck::GridPosition{1, 0, 0}));
  EXPECT_EQ(body.module(2).grid, (lamarck::GridPosition{0, 1, 0}));
  EXPECT_EQ(body.module(3).grid, (lamarck::GridPosition{2, 0, 0}));
  EXPECT_EQ(body.originalIndex(), (std::vector<int>{0, 1, 3, 2}));
  EXPECT_EQ(body.treeDistance(3, 2), 3);
}

TEST(BodyGrid, RotatedHingeTurnsBrickSlotsIntoZ) {
  // core -> hinge rotated 90 degrees -> brick -> brick at the brick's left slot: rises in z.
  const Body body = Body::fromSpecs(
      {{kCore, 0, -1, 0}, {kHinge, 1, 0, 0}, {kBrick, 0, 1, 0}, {kBrick, 0, 2, lamarck::slot::kBrickLeft}}, 10);
  EXPECT_EQ(body.module(3).grid, (lamarck::GridPosition{2, 0, 1}));
}

TEST(BodyValidation, RejectsRotatedCore) {
  EXPECT_NE(rejection({{kCore, 1, -1, 0}}).find("cannot be rotated"), std::string::npos);
}

TEST(BodyValidation, RejectsModulesInOneCell) {
  // core -> front brick -> left brick -> left brick -> left brick: the fourth brick is back at
  // the core's right... build a ring: (1,0) -> (1,1) -> (0,1) -> (0,0)? The core is there.
  const std::string message =
      rejection({{kCore, 0, -1, 0}, {kBrick, 0, 0, 0}, {kBrick, 0, 1, 1}, {kBrick, 0, 2, 1}, {kBrick, 0, 3, 1}});
  EXPECT_NE(message.find("occupy the same grid cell (0, 0, 0)"), std::string::npos) << message;
}
