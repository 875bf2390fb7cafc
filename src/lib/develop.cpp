#include "lamarck_core/develop.hpp"

#include <deque>
#include <set>
#include <stdexcept>
#include <string>

namespace lamarck {

namespace {

struct Growing {
  int index = 0;  ///< in the spec list
  ModuleType type = ModuleType::kCore;
  int depth = 0;
  GridPosition cell{0, 0, 0};
  IntRotation orientation{};
};

/// Index (into values) of the largest of values[first..first+count), the first one on ties.
int argmax(const CppnOutputs& values, int first, int count) {
  int best = first;
  for (int i = first + 1; i < first + count; ++i) {
    if (values[static_cast<std::size_t>(i)] > values[static_cast<std::size_t>(best)]) {
      best = i;
    }
  }
  return best;
}

constexpr int kTypeChoices = 3;      // empty, brick, hinge
constexpr int kRotationChoices = 2;  // 0, 90 degrees

}  // namespace

std::vector<ModuleSpec> developSpecs(const CppnGenome& genome, const RobotConfig& robot) {
  if (robot.max_modules < 1) {
    throw std::invalid_argument("developBody: max_modules is " + std::to_string(robot.max_modules) +
                                " (a body needs at least the core)");
  }
  const CppnNetwork network = genome.network();
  std::vector<ModuleSpec> specs{ModuleSpec{static_cast<int>(ModuleType::kCore), 0, -1, 0}};
  std::set<GridPosition> claimed{GridPosition{0, 0, 0}};
  std::deque<Growing> queue{Growing{0, ModuleType::kCore, 0, GridPosition{0, 0, 0}, rotationZ(0)}};
  const auto full = [&specs, &robot] { return static_cast<int>(specs.size()) >= robot.max_modules; };
  while (!queue.empty() && !full()) {
    const Growing parent = queue.front();
    queue.pop_front();
    for (int s = 0; s < slotCount(parent.type) && !full(); ++s) {
      // The child's cell depends only on the parent's orientation and the slot: its own roll
      // (rotationX) leaves its x axis, the direction it grows in, unchanged.
      const IntRotation slot_frame = multiply(parent.orientation, rotationZ(slotQuarterTurns(parent.type, s)));
      const GridPosition step = rotate(slot_frame, GridPosition{1, 0, 0});
      const GridPosition cell{parent.cell[0] + step[0], parent.cell[1] + step[1], parent.cell[2] + step[2]};
      if (!claimed.insert(cell).second) {
        continue;  // taken: this branch ends here
      }
      const int depth = parent.depth + 1;
      const CppnOutputs out = network.evaluate(cppnInputs(cell[0], cell[1], cell[2], depth));
      const int type_output = argmax(out, cppn::kOutputEmpty, kTypeChoices);
      if (type_output == cppn::kOutputEmpty) {
        continue;  // empty: the cell stays claimed
      }
      const ModuleType type = type_output == cppn::kOutputBrick ? ModuleType::kBrick : ModuleType::kHinge;
      if (type == ModuleType::kHinge && cell[0] == 0 && cell[1] == 0) {
        // Straight above or below the core: the brain genotype has no cell for a hinge there
        // (its 2D projection is the core's cell), so the slot stays empty, as if the CPPN said so.
        continue;
      }
      const int rotation = argmax(out, cppn::kOutputRotation0, kRotationChoices) - cppn::kOutputRotation0;
      specs.push_back(ModuleSpec{static_cast<int>(type), rotation, parent.index, s});
      queue.push_back(
          Growing{static_cast<int>(specs.size()) - 1, type, depth, cell, multiply(slot_frame, rotationX(rotation))});
    }
  }
  return specs;
}

Body developBody(const CppnGenome& genome, const RobotConfig& robot) {
  return Body::fromSpecs(developSpecs(genome, robot), robot.max_modules);
}

}  // namespace lamarck
