#include "lamarck_core/develop.hpp"

#include <array>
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

/// Index (into values) of the largest (or, with `lowest`, the smallest) of
/// values[first..first+count), the first one on ties.
int choose(const CppnOutputs& values, int first, int count, bool lowest) {
  int best = first;
  for (int i = first + 1; i < first + count; ++i) {
    const double v = values[static_cast<std::size_t>(i)];
    const double b = values[static_cast<std::size_t>(best)];
    if (lowest ? v < b : v > b) {
      best = i;
    }
  }
  return best;
}

/// The slots of a module in the order development visits them.
std::vector<int> visitOrder(ModuleType type, const CppnConfig& cppn) {
  std::vector<int> order;
  if (type != ModuleType::kCore) {
    for (int s = 0; s < slotCount(type); ++s) {
      order.push_back(s);
    }
    return order;
  }
  std::vector<bool> seen(static_cast<std::size_t>(slotCount(type)), false);
  for (const std::string& name : cppn.core_slot_order) {
    for (int s = 0; s < slotCount(type); ++s) {
      if (slotName(type, s) == name && !seen[static_cast<std::size_t>(s)]) {
        seen[static_cast<std::size_t>(s)] = true;
        order.push_back(s);
      }
    }
  }
  if (static_cast<int>(order.size()) != slotCount(type) || cppn.core_slot_order.size() != order.size()) {
    throw std::invalid_argument("developBody: cppn.core_slot_order must name each of the core's 4 slots once");
  }
  return order;
}

constexpr int kTypeChoices = 3;      // empty, brick, hinge
constexpr int kRotationChoices = 2;  // 0, 90 degrees

}  // namespace

std::vector<ModuleSpec> developSpecs(const CppnGenome& genome, const RobotConfig& robot, const CppnConfig& cppn) {
  if (robot.max_modules < 1) {
    throw std::invalid_argument("developBody: max_modules is " + std::to_string(robot.max_modules) +
                                " (a body needs at least the core)");
  }
  const CppnNetwork network = genome.network();
  std::vector<ModuleSpec> specs{ModuleSpec{static_cast<int>(ModuleType::kCore), 0, -1, 0}};
  std::set<GridPosition> claimed{GridPosition{0, 0, 0}};
  std::deque<Growing> queue{Growing{0, ModuleType::kCore, 0, GridPosition{0, 0, 0}, rotationZ(0)}};
  const auto full = [&specs, &robot] { return static_cast<int>(specs.size()) >= robot.max_modules; };
  const bool lowest = cppn.output_choice == OutputChoice::kLowest;
  const std::array<std::vector<int>, 3> orders{
      visitOrder(ModuleType::kCore, cppn), visitOrder(ModuleType::kBrick, cppn), visitOrder(ModuleType::kHinge, cppn)};
  while (!queue.empty() && !full()) {
    const Growing parent = queue.front();
    queue.pop_front();
    const std::vector<int>& order = orders[static_cast<std::size_t>(parent.type)];
    for (std::size_t k = 0; k < order.size() && !full(); ++k) {
      const int s = order[k];
      // The child's cell depends only on the parent's orientation and the slot: its own roll
      // (rotationX) leaves its x axis, the direction it grows in, unchanged.
      const IntRotation slot_frame = multiply(parent.orientation, rotationZ(slotQuarterTurns(parent.type, s)));
      const GridPosition step = rotate(slot_frame, GridPosition{1, 0, 0});
      const GridPosition cell{parent.cell[0] + step[0], parent.cell[1] + step[1], parent.cell[2] + step[2]};
      if (!claimed.insert(cell).second) {
        continue;  // taken: this branch ends here
      }
      const int depth = parent.depth + 1;
      // The CPPN is queried in the original code's development frame, where the core's front
      // is -y and its left +x: our cell (x, y, z) is its (y, -x, z).
      const CppnOutputs out = network.evaluate(cppnInputs(cell[1], -cell[0], cell[2], depth));
      const int type_output = choose(out, cppn::kOutputEmpty, kTypeChoices, lowest);
      if (type_output == cppn::kOutputEmpty) {
        continue;  // empty: the cell stays claimed
      }
      const ModuleType type = type_output == cppn::kOutputBrick ? ModuleType::kBrick : ModuleType::kHinge;
      const int rotation = choose(out, cppn::kOutputRotation0, kRotationChoices, lowest) - cppn::kOutputRotation0;
      specs.push_back(ModuleSpec{static_cast<int>(type), rotation, parent.index, s});
      queue.push_back(
          Growing{static_cast<int>(specs.size()) - 1, type, depth, cell, multiply(slot_frame, rotationX(rotation))});
    }
  }
  // The visiting order decides which module claims a cell first; the result is given in the
  // body's own order (breadth-first by slot index).
  return Body::fromSpecs(specs, robot.max_modules).specs();
}

Body developBody(const CppnGenome& genome, const RobotConfig& robot, const CppnConfig& cppn) {
  return Body::fromSpecs(developSpecs(genome, robot, cppn), robot.max_modules);
}

}  // namespace lamarck
