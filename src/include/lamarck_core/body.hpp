// The body of a modular robot: a tree of core, brick and hinge modules.
//
// Modules are stored in breadth-first order with the core at index 0. Each module names its
// parent and the slot of the parent it is attached to, and a rotation (0 or 90 degrees) that
// rolls it about the attachment axis. A Body that exists has passed validation.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace lamarck {

enum class ModuleType : std::uint8_t { kCore = 0, kBrick = 1, kHinge = 2 };

/// Slots of each module type. A child at slot s of its parent is turned about the parent's z
/// axis by slotQuarterTurns(type, s) and placed one grid cell further along the turned x axis.
namespace slot {
constexpr int kCoreFront = 0;
constexpr int kCoreRight = 1;
constexpr int kCoreBack = 2;
constexpr int kCoreLeft = 3;
constexpr int kBrickFront = 0;
constexpr int kBrickLeft = 1;
constexpr int kBrickRight = 2;
constexpr int kHingeAttachment = 0;
}  // namespace slot

/// Number of child slots of a module type (core 4, brick 3, hinge 1).
int slotCount(ModuleType type);
/// Yaw of a slot about the parent's z axis in quarter turns (front 0, left 1, back 2, right 3).
int slotQuarterTurns(ModuleType type, int slot);
std::string moduleTypeName(ModuleType type);
std::string slotName(ModuleType type, int slot);

/// One module as given by a producer (a robot file, a message, development of a genome).
struct ModuleSpec {
  int type = 0;      ///< ModuleType as an integer, so that unknown values can be rejected.
  int rotation = 0;  ///< 0 or 1, in quarter turns (90 degrees) about the attachment axis.
  int parent = -1;   ///< Index of the parent module; -1 for the core.
  int slot = 0;      ///< Slot of the parent this module is attached to.

  bool operator==(const ModuleSpec& o) const {
    return type == o.type && rotation == o.rotation && parent == o.parent && slot == o.slot;
  }
  bool operator!=(const ModuleSpec& o) const { return !(*this == o); }
};

using GridPosition = std::array<int, 3>;

/// Integer rotation matrix (multiples of 90 degrees).
using IntRotation = std::array<std::array<int, 3>, 3>;

struct Module {
  ModuleType type = ModuleType::kCore;
  int rotation = 0;
  int parent = -1;
  int slot = 0;
  int depth = 0;               ///< Tree distance to the core.
  GridPosition grid{0, 0, 0};  ///< Cell in the body grid, the core at the origin.
  IntRotation orientation{};   ///< Orientation of the module frame in the body frame.
  std::vector<int> children;   ///< Indices of the children, in slot order.
};

/// A validated body. Construct with Body::fromSpecs, which throws std::invalid_argument with a
/// message that names the first problem found.
class Body {
 public:
  /// Validates and builds a body. The specs may come in any order: the body is re-ordered
  /// breadth-first (by slot) from the core, and originalIndex() maps back. Rejected: no core or
  /// two, a rotated core, unknown types, rotations other than 0/1, missing parents, slots the
  /// parent lacks or uses twice, cycles, more than max_modules, two modules in one grid cell.
  static Body fromSpecs(const std::vector<ModuleSpec>& specs, int max_modules);

  const std::vector<Module>& modules() const { return modules_; }
  std::size_t size() const { return modules_.size(); }
  const Module& module(int i) const { return modules_.at(static_cast<std::size_t>(i)); }

  /// Indices of the hinges in breadth-first order: the order of the CPG oscillators.
  const std::vector<int>& hinges() const { return hinges_; }

  /// Number of edges on the tree path between two modules.
  int treeDistance(int a, int b) const;

  /// The body back as specs, in breadth-first order.
  std::vector<ModuleSpec> specs() const;

  /// Index in the specs given to fromSpecs of each module here.
  const std::vector<int>& originalIndex() const { return original_index_; }

  int count(ModuleType type) const;

 private:
  std::vector<Module> modules_;
  std::vector<int> hinges_;
  std::vector<int> original_index_;
};

/// Rotation about z by quarter turns, and about x (roll) by quarter turns.
IntRotation rotationZ(int quarter_turns);
IntRotation rotationX(int quarter_turns);
IntRotation multiply(const IntRotation& a, const IntRotation& b);
GridPosition rotate(const IntRotation& r, const GridPosition& v);

}  // namespace lamarck
