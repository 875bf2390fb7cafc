#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "lamarck_core/body.hpp"
#include "lamarck_core/morphology.hpp"
#include "lamarck_core/robot_file.hpp"

using lamarck::Body;
using lamarck::GridPosition;
using lamarck::IntRotation;
using lamarck::ModuleSpec;
using lamarck::ModuleType;
using lamarck::MorphologicalTraits;
namespace slot = lamarck::slot;

namespace {

constexpr int kCore = 0;
constexpr int kBrick = 1;
constexpr int kHinge = 2;
constexpr int kMaxModules = 20;

MorphologicalTraits traitsOf(const std::vector<ModuleSpec>& specs) {
  return lamarck::morphologicalTraits(Body::fromSpecs(specs, kMaxModules));
}

// -------------------------------------------------------------------------------------------------------------------
// The authors' code, transcribed: darwinian_evolution/morphological_measures.py ("MM" below, the file the optimizers
// import) and Body.to_grid of core/revolve2/core/modular_robot/_body.py, git main of
// onerachel/Lamarckian_vs_Darwinian. Python's semantics are kept: floor division, true division, negative indices
// counting from the end; ZeroDivisionError and IndexError become an empty optional.

/// Python's a // b for b > 0.
int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

/// Python's index i into a list of n: a negative i counts from the end; out of range raises IndexError.
std::size_t pyIndex(int i, int n) {
  if (i >= n || i < -n) {
    throw std::out_of_range("IndexError: list index out of range");
  }
  return static_cast<std::size_t>(i < 0 ? i + n : i);
}

int childAt(const Body& body, int index, int child_slot) {
  for (int child : body.module(index).children) {
    if (body.module(child).slot == child_slot) {
      return child;
    }
  }
  return -1;
}

/// _GridMaker._make_grid_recur, _body.py:223-283.
void makeGridRecur(const Body& body, int index, const GridPosition& position, const IntRotation& orientation,
                   std::vector<std::pair<GridPosition, int>>& cells) {
  cells.emplace_back(position, index);
  const lamarck::Module& module = body.module(index);
  // (child slot, yaw in quarter turns) in the order of _body.py:231-236 (core) and 252-256 (brick).
  std::vector<std::pair<int, int>> slots;
  if (module.type == ModuleType::kCore) {
    slots = {{slot::kCoreFront, 0}, {slot::kCoreBack, 2}, {slot::kCoreLeft, 1}, {slot::kCoreRight, 3}};
  } else if (module.type == ModuleType::kBrick) {
    slots = {{slot::kBrickFront, 0}, {slot::kBrickLeft, 1}, {slot::kBrickRight, 3}};
  } else {
    slots = {{slot::kHingeAttachment, 0}};
  }
  for (const auto& [child_slot, yaw] : slots) {
    const int child = childAt(body, index, child_slot);
    if (child < 0) {
      continue;
    }
    const IntRotation roll = lamarck::rotationX(body.module(child).rotation);
    // Core and brick: orientation * yaw * roll (_body.py:242-246). Hinge: the roll alone (_body.py:277).
    const IntRotation rotation = module.type == ModuleType::kHinge
                                     ? roll
                                     : lamarck::multiply(lamarck::multiply(orientation, lamarck::rotationZ(yaw)), roll);
    const GridPosition step = lamarck::rotate(rotation, GridPosition{1, 0, 0});
    makeGridRecur(body, child, {position[0] + step[0], position[1] + step[1], position[2] + step[2]}, rotation, cells);
  }
}

/// Body.to_grid (_body.py:195-221): module indices (-1 for None) on a dense grid, a later cell overwriting.
struct AuthorsGrid {
  std::array<int, 3> size{};                  ///< depth, width, height
  std::array<int, 3> core{};                  ///< core_grid_position
  std::vector<int> cells;                     ///< [x][y][z]
  std::vector<GridPosition> module_position;  ///< Each module's cell (before the shift), by body index.

  int at(const std::array<int, 3>& p) const {
    const std::size_t x = pyIndex(p[0], size[0]);
    const std::size_t y = pyIndex(p[1], size[1]);
    const std::size_t z = pyIndex(p[2], size[2]);
    return cells[(x * static_cast<std::size_t>(size[1]) + y) * static_cast<std::size_t>(size[2]) + z];
  }
};

AuthorsGrid authorsGrid(const Body& body) {
  std::vector<std::pair<GridPosition, int>> cells;
  makeGridRecur(body, 0, GridPosition{0, 0, 0}, lamarck::rotationZ(0), cells);
  AuthorsGrid grid;
  grid.module_position.resize(body.size());
  std::array<int, 3> low{0, 0, 0};
  std::array<int, 3> high{0, 0, 0};
  for (const auto& [position, index] : cells) {
    grid.module_position[static_cast<std::size_t>(index)] = position;
    for (std::size_t k = 0; k < 3; ++k) {
      low[k] = std::min(low[k], position[k]);
      high[k] = std::max(high[k], position[k]);
    }
  }
  for (std::size_t k = 0; k < 3; ++k) {
    grid.size[k] = high[k] - low[k] + 1;
    grid.core[k] = -low[k];
  }
  grid.cells.assign(static_cast<std::size_t>(grid.size[0] * grid.size[1] * grid.size[2]), -1);
  for (const auto& [position, index] : cells) {
    const auto x = static_cast<std::size_t>(position[0] - low[0]);
    const auto y = static_cast<std::size_t>(position[1] - low[1]);
    const auto z = static_cast<std::size_t>(position[2] - low[2]);
    grid.cells[(x * static_cast<std::size_t>(grid.size[1]) + y) * static_cast<std::size_t>(grid.size[2]) + z] = index;
  }
  return grid;
}

/// MM:170-246, the mirror about the plane through the core normal to `axis` (2: xy, 1: xz, 0: yz). With
/// bounded_offset the offsets run to max_offset (MM:181, 207, 233); without, to (size - 1) // 2, as in the Revolve2
/// copy (core/revolve2/core/modular_robot/_morphological_measures.py:188, 213, 238). Throws std::out_of_range where
/// Python raises IndexError.
double authorsSymmetry(const Body& body, const AuthorsGrid& grid, int num_modules, std::size_t axis,
                       bool bounded_offset) {
  const std::size_t a = (axis + 1) % 3;
  const std::size_t b = (axis + 2) % 3;
  const int core = grid.core[axis];
  int num_along_plane = 0;
  for (int u = 0; u < grid.size[a]; ++u) {
    for (int v = 0; v < grid.size[b]; ++v) {
      std::array<int, 3> p{};
      p[a] = u;
      p[b] = v;
      p[axis] = core;
      if (grid.at(p) != -1) {
        ++num_along_plane;
      }
    }
  }
  if (num_along_plane == num_modules) {
    return 0.0;
  }
  int num_symmetrical = 0;
  const int max_offset = bounded_offset ? std::min(core, grid.size[axis] - 1 - core) : floorDiv(grid.size[axis] - 1, 2);
  for (int u = 0; u < grid.size[a]; ++u) {
    for (int v = 0; v < grid.size[b]; ++v) {
      for (int offset = 1; offset <= max_offset; ++offset) {
        std::array<int, 3> plus{};
        plus[a] = u;
        plus[b] = v;
        plus[axis] = core + offset;
        std::array<int, 3> minus = plus;
        minus[axis] = core - offset;
        // `x is not None and type(x) == type(mirror)`: the mirror is only read when x is a module.
        const int here = grid.at(plus);
        if (here != -1) {
          const int there = grid.at(minus);
          if (there != -1 && body.module(here).type == body.module(there).type) {
            num_symmetrical += 2;
          }
        }
      }
    }
  }
  return static_cast<double>(num_symmetrical) / (num_modules - num_along_plane);
}

struct AuthorsMeasures {
  int num_modules = 0;
  double branching = 0.0;                      ///< MM:521-530, 372-386, b_max 340-370.
  double rel_num_limbs = 0.0;                  ///< MM:596-607, the stored limbs.
  std::optional<double> length_of_limbs;       ///< MM:543-559; empty where it raises ZeroDivisionError.
  double revolve2_length_of_limbs = 0.0;       ///< The Revolve2 copy, its lines 546-554 and 483-497.
  double coverage = 0.0;                       ///< MM:561-570, 510-519.
  double proportion_2d = 0.0;                  ///< MM:572-585.
  double stored_proportion = 0.0;              ///< darwinian_evolution/_optimizer.py:720-728.
  double xy_symmetry = 0.0;                    ///< MM:170-194.
  double xz_symmetry = 0.0;                    ///< MM:196-220.
  double yz_symmetry = 0.0;                    ///< MM:222-246.
  double symmetry = 0.0;                       ///< MM:587-594.
  std::optional<double> revolve2_yz_symmetry;  ///< The Revolve2 copy's; empty where it raises IndexError.
  double rel_num_hinges = 0.0;                 ///< MM:613-615.
  AuthorsGrid grid;
};

AuthorsMeasures authorsMeasures(const Body& body) {
  AuthorsMeasures out;
  int num_bricks = 0;
  int num_active_hinges = 0;
  int filled_bricks = 0;
  int single_neighbour_bricks = 0;
  int double_neighbour_bricks = 0;
  int double_neighbour_active_hinges = 0;
  for (const lamarck::Module& module : body.modules()) {
    const int children = static_cast<int>(module.children.size());
    if (module.type == ModuleType::kBrick) {
      ++num_bricks;
      filled_bricks += children == 3 ? 1 : 0;            // MM:135-140
      single_neighbour_bricks += children == 0 ? 1 : 0;  // MM:149-154
      double_neighbour_bricks += children == 1 ? 1 : 0;  // MM:156-161
    } else if (module.type == ModuleType::kHinge) {
      ++num_active_hinges;
      double_neighbour_active_hinges += children == 1 ? 1 : 0;  // MM:163-168
    }
  }
  const bool core_is_filled = body.module(0).children.size() == 4;  // MM:132-133
  const int m = 1 + num_bricks + num_active_hinges;                 // MM:288
  out.num_modules = m;

  // MM:364-370, 381-386.
  const int pot_max_filled = std::min(std::max(0, floorDiv(m - 2, 3)), 1 + num_bricks);
  out.branching =
      pot_max_filled == 0 ? 0.0 : static_cast<double>(filled_bricks + (core_is_filled ? 1 : 0)) / pot_max_filled;

  // MM:598-607: 2 * (m - 6) / 3 is true division.
  const double lmax = m >= 6 ? (2.0 * (m - 6)) / 3.0 + ((m - 6) % 3) + 4 : m - 1;
  const int l = single_neighbour_bricks + (num_active_hinges - double_neighbour_active_hinges);
  out.rel_num_limbs = lmax > 0 ? l / lmax : 0.0;

  // MM:552-559, with potential_double_neighbour_bricks_and_active_hinges (MM:479).
  const int potential = std::max(0, num_bricks + num_active_hinges - 1);
  const int e = double_neighbour_bricks + double_neighbour_active_hinges;
  const int e_max = m - 2 - potential;
  if (m < 3) {
    out.length_of_limbs = 0.0;
  } else if (e_max != 0) {
    out.length_of_limbs = static_cast<double>(e) / e_max;
  }
  out.revolve2_length_of_limbs = potential == 0 ? 0.0 : static_cast<double>(e) / potential;

  out.grid = authorsGrid(body);
  const int depth = out.grid.size[0];
  const int width = out.grid.size[1];
  const int height = out.grid.size[2];
  out.coverage = static_cast<double>(m) / (width * height * depth);
  out.proportion_2d = static_cast<double>(std::min(depth, width)) / std::max(depth, width);
  out.stored_proportion = static_cast<double>(std::min({depth, width, height})) / std::max({depth, width, height});
  out.xy_symmetry = authorsSymmetry(body, out.grid, m, 2, true);
  out.xz_symmetry = authorsSymmetry(body, out.grid, m, 1, true);
  out.yz_symmetry = authorsSymmetry(body, out.grid, m, 0, true);
  out.symmetry = std::max({out.xy_symmetry, out.xz_symmetry, out.yz_symmetry});
  try {
    out.revolve2_yz_symmetry = authorsSymmetry(body, out.grid, m, 0, false);
  } catch (const std::out_of_range&) {
    out.revolve2_yz_symmetry.reset();
  }
  out.rel_num_hinges = static_cast<double>(num_active_hinges) / m;
  return out;
}

/// True when to_grid puts every module where Module::grid does (no hinge with a child points other than +x).
bool authorsGridIsRight(const Body& body, const AuthorsMeasures& authors) {
  for (std::size_t i = 0; i < body.size(); ++i) {
    if (authors.grid.module_position[i] != body.modules()[i].grid) {
      return false;
    }
  }
  return true;
}

/// The traits that the authors' code gets right on `body` are ours.
void expectAgreement(const Body& body) {
  const MorphologicalTraits ours = lamarck::morphologicalTraits(body);
  const AuthorsMeasures authors = authorsMeasures(body);
  const int m = ours.module_count;
  EXPECT_EQ(m, authors.num_modules);
  EXPECT_DOUBLE_EQ(ours.branching, authors.branching);
  if (m < 6 || (m - 6) % 3 == 0) {  // where MM:599's true division gives a whole l_max
    EXPECT_DOUBLE_EQ(ours.limbs, authors.rel_num_limbs);
  }
  EXPECT_DOUBLE_EQ(ours.length_of_limbs, authors.revolve2_length_of_limbs);
  EXPECT_DOUBLE_EQ(static_cast<double>(ours.hinge_count) / m, authors.rel_num_hinges);
  if (authorsGridIsRight(body, authors)) {
    EXPECT_DOUBLE_EQ(ours.coverage, authors.coverage);
    EXPECT_DOUBLE_EQ(ours.proportion, authors.proportion_2d);
    EXPECT_DOUBLE_EQ(ours.xy_symmetry, authors.xy_symmetry);
    EXPECT_DOUBLE_EQ(ours.xz_symmetry, authors.xz_symmetry);
    EXPECT_DOUBLE_EQ(ours.yz_symmetry, authors.yz_symmetry);
    EXPECT_DOUBLE_EQ(ours.symmetry, authors.symmetry);
  }
}

// -------------------------------------------------------------------------------------------------------------------
// Bodies.

const std::vector<ModuleSpec> kLoneCore{{kCore, 0, -1, 0}};

/// The "+": a hinge on each core slot.
const std::vector<ModuleSpec> kPlus{{kCore, 0, -1, 0},
                                    {kHinge, 0, 0, slot::kCoreFront},
                                    {kHinge, 0, 0, slot::kCoreRight},
                                    {kHinge, 0, 0, slot::kCoreBack},
                                    {kHinge, 0, 0, slot::kCoreLeft}};

/// C H B H B ... along +x, `modules` modules in all.
std::vector<ModuleSpec> snake(int modules) {
  std::vector<ModuleSpec> specs{{kCore, 0, -1, 0}};
  for (int i = 1; i < modules; ++i) {
    specs.push_back({i % 2 == 1 ? kHinge : kBrick, 0, i - 1, 0});  // slot 0: a hinge's attachment, a brick's front
  }
  return specs;
}

/// Bricks: an L from the core's front, turning left, and one brick behind the core.
///   y=2            B4
///   y=1            B3
///   y=0  B5 C  B1 B2
const std::vector<ModuleSpec> kL{{kCore, 0, -1, 0},
                                 {kBrick, 0, 0, slot::kCoreFront},
                                 {kBrick, 0, 1, slot::kBrickFront},
                                 {kBrick, 0, 2, slot::kBrickLeft},
                                 {kBrick, 0, 3, slot::kBrickFront},
                                 {kBrick, 0, 0, slot::kCoreBack}};

/// A random tree of up to `modules` modules: each new module, a brick or a hinge, rotated or not, goes to a random
/// free slot.
std::vector<ModuleSpec> randomSpecs(std::mt19937& rng, int modules) {
  std::vector<ModuleSpec> specs{{kCore, 0, -1, 0}};
  std::vector<std::pair<int, int>> free_slots;
  for (int s = 0; s < 4; ++s) {
    free_slots.emplace_back(0, s);
  }
  std::bernoulli_distribution coin(0.5);
  while (static_cast<int>(specs.size()) < modules && !free_slots.empty()) {
    std::uniform_int_distribution<std::size_t> pick(0, free_slots.size() - 1);
    const std::size_t chosen = pick(rng);
    const auto [parent, parent_slot] = free_slots[chosen];
    free_slots.erase(free_slots.begin() + static_cast<std::ptrdiff_t>(chosen));
    const int type = coin(rng) ? kBrick : kHinge;
    specs.push_back({type, coin(rng) ? 1 : 0, parent, parent_slot});
    const int index = static_cast<int>(specs.size()) - 1;
    for (int s = 0; s < (type == kBrick ? 3 : 1); ++s) {
      free_slots.emplace_back(index, s);
    }
  }
  return specs;
}

}  // namespace

// -------------------------------------------------------------------------------------------------------------------
// Hand-worked bodies.

TEST(MorphologicalTraits, LoneCore) {
  const MorphologicalTraits t = traitsOf(kLoneCore);
  EXPECT_EQ(t.module_count, 1);
  EXPECT_DOUBLE_EQ(t.branching, 0.0);        // b_max = min(max(0, floor(-1 / 3)), 1 + 0) = 0
  EXPECT_DOUBLE_EQ(t.limbs, 0.0);            // l_max = m - 1 = 0
  EXPECT_DOUBLE_EQ(t.length_of_limbs, 0.0);  // e_max = 0 below 3 modules
  EXPECT_DOUBLE_EQ(t.coverage, 1.0);         // 1 / (1 * 1 * 1)
  EXPECT_DOUBLE_EQ(t.joints, 0.0);           // j_max = 0 below 3 modules
  EXPECT_DOUBLE_EQ(t.proportion, 1.0);       // 1 / 1
  EXPECT_DOUBLE_EQ(t.size, 1.0);
  EXPECT_DOUBLE_EQ(t.symmetry, 0.0);  // no module off any plane
  expectAgreement(Body::fromSpecs(kLoneCore, kMaxModules));
}

TEST(MorphologicalTraits, PlusOfHinges) {
  const MorphologicalTraits t = traitsOf(kPlus);
  EXPECT_EQ(t.module_count, 5);
  EXPECT_EQ(t.hinge_count, 4);
  EXPECT_DOUBLE_EQ(t.branching, 1.0);        // the filled core / min(floor(3 / 3), 1 + 0 bricks) = 1 / 1
  EXPECT_DOUBLE_EQ(t.limbs, 1.0);            // 4 childless hinges / (m - 1 = 4)
  EXPECT_DOUBLE_EQ(t.length_of_limbs, 0.0);  // no module has one child: 0 / (5 - 2)
  EXPECT_DOUBLE_EQ(t.coverage, 5.0 / 9.0);   // 5 / (3 * 3 * 1)
  EXPECT_DOUBLE_EQ(t.joints, 0.0);           // no hinge has a child: 0 / (5 - 2)
  EXPECT_DOUBLE_EQ(t.proportion, 1.0);       // 3 / 3
  EXPECT_DOUBLE_EQ(t.size, 5.0);
  EXPECT_DOUBLE_EQ(t.yz_symmetry, 1.0);  // the front and back hinges mirror each other: 2 / 2
  EXPECT_DOUBLE_EQ(t.xz_symmetry, 1.0);  // the left and right ones: 2 / 2
  EXPECT_DOUBLE_EQ(t.xy_symmetry, 0.0);  // flat
  EXPECT_DOUBLE_EQ(t.symmetry, 1.0);
  expectAgreement(Body::fromSpecs(kPlus, kMaxModules));
}

TEST(MorphologicalTraits, Snake) {
  // C H B H B along +x.
  const MorphologicalTraits t = traitsOf(snake(5));
  EXPECT_DOUBLE_EQ(t.branching, 0.0);        // nothing filled; b_max = min(floor(3 / 3), 1 + 2) = 1
  EXPECT_DOUBLE_EQ(t.limbs, 0.25);           // the last brick / (m - 1 = 4)
  EXPECT_DOUBLE_EQ(t.length_of_limbs, 1.0);  // H, B, H have one child each: 3 / (5 - 2)
  EXPECT_DOUBLE_EQ(t.coverage, 1.0);         // 5 / (5 * 1 * 1)
  EXPECT_DOUBLE_EQ(t.joints, 2.0 / 3.0);     // both hinges carry a brick: 2 / (5 - 2)
  EXPECT_DOUBLE_EQ(t.proportion, 0.2);       // 1 / 5
  EXPECT_DOUBLE_EQ(t.size, 5.0);
  EXPECT_DOUBLE_EQ(t.symmetry, 0.0);  // nothing behind the core; all on the x-y and x-z planes
  expectAgreement(Body::fromSpecs(snake(5), kMaxModules));
}

TEST(MorphologicalTraits, AsymmetricL) {
  const MorphologicalTraits t = traitsOf(kL);
  EXPECT_EQ(t.module_count, 6);
  EXPECT_DOUBLE_EQ(t.branching, 0.0);         // nothing filled; b_max = min(floor(4 / 3), 1 + 5) = 1
  EXPECT_DOUBLE_EQ(t.limbs, 0.5);             // B4, B5 / (2 floor(0 / 3) + 0 + 4 = 4)
  EXPECT_DOUBLE_EQ(t.length_of_limbs, 0.75);  // B1, B2, B3 / (6 - 2)
  EXPECT_DOUBLE_EQ(t.coverage, 0.5);          // 6 / (4 * 3 * 1)
  EXPECT_DOUBLE_EQ(t.joints, 0.0);            // no hinge
  EXPECT_DOUBLE_EQ(t.proportion, 0.75);       // 3 / 4
  EXPECT_DOUBLE_EQ(t.size, 6.0);
  EXPECT_DOUBLE_EQ(t.yz_symmetry, 0.4);  // of B1..B5, all off x = 0, B1 and B5 mirror each other: 2 / 5
  EXPECT_DOUBLE_EQ(t.xz_symmetry, 0.0);  // B3, B4, off y = 0, have no mirror: 0 / 2
  EXPECT_DOUBLE_EQ(t.xy_symmetry, 0.0);  // flat
  EXPECT_DOUBLE_EQ(t.symmetry, 0.4);
  expectAgreement(Body::fromSpecs(kL, kMaxModules));
}

TEST(MorphologicalTraits, MirrorNeedsTheSameType) {
  // H C B along +x: the hinge behind the core is no mirror of the brick in front.
  const std::vector<ModuleSpec> specs{
      {kCore, 0, -1, 0}, {kBrick, 0, 0, slot::kCoreFront}, {kHinge, 0, 0, slot::kCoreBack}};
  EXPECT_DOUBLE_EQ(traitsOf(specs).yz_symmetry, 0.0);  // 0 / 2
  EXPECT_DOUBLE_EQ(traitsOf(specs).symmetry, 0.0);
  expectAgreement(Body::fromSpecs(specs, kMaxModules));
}

TEST(MorphologicalTraits, RolledHingeTurnsTheBrickSlotsUpright) {
  // C -front- H (rolled a quarter turn) - B, whose left and right slots then point up (+z) and down (-z).
  const std::vector<ModuleSpec> specs{{kCore, 0, -1, 0},
                                      {kHinge, 1, 0, slot::kCoreFront},
                                      {kBrick, 0, 1, slot::kHingeAttachment},
                                      {kBrick, 0, 2, slot::kBrickLeft},
                                      {kBrick, 0, 2, slot::kBrickRight}};
  const Body body = Body::fromSpecs(specs, kMaxModules);
  ASSERT_EQ(body.module(3).grid, (GridPosition{2, 0, 1}));
  const MorphologicalTraits t = lamarck::morphologicalTraits(body);
  EXPECT_DOUBLE_EQ(t.branching, 0.0);              // B has 2 of its 3 slots filled; b_max = 1
  EXPECT_DOUBLE_EQ(t.limbs, 0.5);                  // the upper and the lower brick / 4
  EXPECT_DOUBLE_EQ(t.length_of_limbs, 1.0 / 3.0);  // only H has one child: 1 / (5 - 2)
  EXPECT_DOUBLE_EQ(t.coverage, 5.0 / 9.0);         // 5 / (3 * 1 * 3)
  EXPECT_DOUBLE_EQ(t.joints, 1.0 / 3.0);           // H: 1 / (5 - 2)
  EXPECT_DOUBLE_EQ(t.proportion, 1.0 / 3.0);       // the footprint is 3 x 1
  EXPECT_EQ(t.height, 3);
  EXPECT_DOUBLE_EQ(t.xy_symmetry, 1.0);  // the upper and the lower brick: 2 / 2
  EXPECT_DOUBLE_EQ(t.symmetry, 1.0);
  // to_grid loses the hinge's roll and lays the branches flat: the same coverage on another footprint.
  const AuthorsMeasures authors = authorsMeasures(body);
  EXPECT_EQ(authors.grid.module_position[3], (GridPosition{2, 1, 0}));
  EXPECT_DOUBLE_EQ(authors.coverage, 5.0 / 9.0);  // 5 / (3 * 3 * 1)
  EXPECT_DOUBLE_EQ(authors.proportion_2d, 1.0);   // 3 / 3
  EXPECT_DOUBLE_EQ(authors.xz_symmetry, 1.0);
}

TEST(MorphologicalTraits, PaperPlusRobotFile) {
  // config/robots/plus.yaml: a hinge and then a brick on each side of the core.
  const std::string path = std::string(LAMARCK_CONFIG_DIR) + "/robots/plus.yaml";
  const Body body = Body::fromSpecs(lamarck::loadRobotFile(path).modules, kMaxModules);
  const MorphologicalTraits t = lamarck::morphologicalTraits(body);
  EXPECT_EQ(t.module_count, 9);
  EXPECT_DOUBLE_EQ(t.branching, 0.5);              // the core / min(floor(7 / 3), 1 + 4) = 1 / 2
  EXPECT_DOUBLE_EQ(t.limbs, 4.0 / 6.0);            // 4 bricks / (2 floor(3 / 3) + 0 + 4)
  EXPECT_DOUBLE_EQ(t.length_of_limbs, 4.0 / 7.0);  // 4 hinges / (9 - 2)
  EXPECT_DOUBLE_EQ(t.coverage, 9.0 / 25.0);        // 9 / (5 * 5 * 1)
  EXPECT_DOUBLE_EQ(t.joints, 4.0 / 7.0);           // 4 hinges with a brick / (9 - 2)
  EXPECT_DOUBLE_EQ(t.proportion, 1.0);             // 5 / 5
  EXPECT_DOUBLE_EQ(t.symmetry, 1.0);               // 4 / 4 about either vertical plane
  // to_grid puts each hinge's brick one cell along +x: the back one on the core, the side ones beside the front
  // hinge. The tree counts do not depend on the grid.
  const AuthorsMeasures authors = authorsMeasures(body);
  EXPECT_FALSE(authorsGridIsRight(body, authors));
  EXPECT_DOUBLE_EQ(authors.coverage, 0.75);          // 9 / (4 * 3 * 1)
  EXPECT_DOUBLE_EQ(authors.xz_symmetry, 0.8);        // 8 cells for 9 modules; 4 cells on y = 0: 4 / (9 - 4)
  EXPECT_DOUBLE_EQ(authors.yz_symmetry, 1.0 / 3.0);  // 3 cells on x = 0, front and back hinge: 2 / (9 - 3)
  EXPECT_DOUBLE_EQ(authors.symmetry, 0.8);
  EXPECT_DOUBLE_EQ(authors.branching, t.branching);
  EXPECT_DOUBLE_EQ(authors.rel_num_limbs, t.limbs);
}

// -------------------------------------------------------------------------------------------------------------------
// Where the authors' code is wrong, and what ours gives there.

TEST(AuthorsCode, LengthOfLimbsDividesByZeroFromThreeModules) {
  // MM:554: e_max = m - 2 - max(0, m - 2) = 0, so e / e_max raises for every body of 3 or more modules.
  EXPECT_EQ(authorsMeasures(Body::fromSpecs(kLoneCore, kMaxModules)).length_of_limbs.value_or(-1.0), 0.0);
  EXPECT_EQ(authorsMeasures(Body::fromSpecs(snake(2), kMaxModules)).length_of_limbs.value_or(-1.0), 0.0);
  for (int m = 3; m <= 10; ++m) {
    const Body body = Body::fromSpecs(snake(m), kMaxModules);
    EXPECT_FALSE(authorsMeasures(body).length_of_limbs.has_value()) << m;
    // Ours: the paper's e_max = m - 2, which a snake (all but the core and the last module in the chain) fills.
    const MorphologicalTraits t = lamarck::morphologicalTraits(body);
    EXPECT_EQ(t.extension_max, m - 2) << m;
    EXPECT_DOUBLE_EQ(t.length_of_limbs, 1.0) << m;
  }
  EXPECT_FALSE(authorsMeasures(Body::fromSpecs(kPlus, kMaxModules)).length_of_limbs.has_value());
  EXPECT_FALSE(authorsMeasures(Body::fromSpecs(kL, kMaxModules)).length_of_limbs.has_value());
  // The Revolve2 copy divides by m - 2 and gets ours: 3 / 4 for the L.
  EXPECT_DOUBLE_EQ(authorsMeasures(Body::fromSpecs(kL, kMaxModules)).revolve2_length_of_limbs, 0.75);
}

TEST(AuthorsCode, LimbMaximumUsesTrueDivision) {
  // m = 7: l_max = 2 floor(1 / 3) + 1 + 4 = 5; MM:599 gives 2 / 3 + 1 + 4.
  const Body snake7 = Body::fromSpecs(snake(7), kMaxModules);
  EXPECT_EQ(lamarck::morphologicalTraits(snake7).limb_max, 5);
  EXPECT_DOUBLE_EQ(lamarck::morphologicalTraits(snake7).limbs, 0.2);  // 1 / 5
  EXPECT_DOUBLE_EQ(authorsMeasures(snake7).rel_num_limbs, 1.0 / (2.0 / 3.0 + 1.0 + 4.0));
  // m = 8 with 6 leaves, the most there can be: ours 6 / 6, the authors' 6 / (4 / 3 + 2 + 4).
  //   y=1          H  H
  //   y=0       H  C  B  H
  //   y=-1         H  H
  const std::vector<ModuleSpec> star{{kCore, 0, -1, 0},
                                     {kBrick, 0, 0, slot::kCoreFront},
                                     {kHinge, 0, 0, slot::kCoreRight},
                                     {kHinge, 0, 0, slot::kCoreBack},
                                     {kHinge, 0, 0, slot::kCoreLeft},
                                     {kHinge, 0, 1, slot::kBrickFront},
                                     {kHinge, 0, 1, slot::kBrickLeft},
                                     {kHinge, 0, 1, slot::kBrickRight}};
  const Body body = Body::fromSpecs(star, kMaxModules);
  const MorphologicalTraits t = lamarck::morphologicalTraits(body);
  EXPECT_EQ(t.limb_count, 6);
  EXPECT_DOUBLE_EQ(t.limbs, 1.0);
  EXPECT_DOUBLE_EQ(t.branching, 1.0);  // the core and B: 2 / min(floor(6 / 3), 1 + 1)
  EXPECT_DOUBLE_EQ(authorsMeasures(body).rel_num_limbs, 6.0 / (4.0 / 3.0 + 2.0 + 4.0));
  expectAgreement(body);
}

TEST(AuthorsCode, GridDropsTheHingeOrientation) {
  // C -left- H - B: the brick continues along +y to (0, 2, 0); to_grid puts it at (1, 1, 0).
  const std::vector<ModuleSpec> bent{
      {kCore, 0, -1, 0}, {kHinge, 0, 0, slot::kCoreLeft}, {kBrick, 0, 1, slot::kHingeAttachment}};
  const Body body = Body::fromSpecs(bent, kMaxModules);
  const MorphologicalTraits t = lamarck::morphologicalTraits(body);
  const AuthorsMeasures authors = authorsMeasures(body);
  EXPECT_EQ(body.module(2).grid, (GridPosition{0, 2, 0}));
  EXPECT_EQ(authors.grid.module_position[2], (GridPosition{1, 1, 0}));
  EXPECT_DOUBLE_EQ(t.coverage, 1.0);          // 3 / (1 * 3 * 1)
  EXPECT_DOUBLE_EQ(authors.coverage, 0.75);   // 3 / (2 * 2 * 1)
  EXPECT_DOUBLE_EQ(t.proportion, 1.0 / 3.0);  // 1 / 3
  EXPECT_DOUBLE_EQ(authors.proportion_2d, 1.0);
  // With a brick at the core's front left as well, to_grid puts two modules in one cell and coverage exceeds 1.
  //   y=2  B4
  //   y=1  H3 B2
  //   y=0  C  B1
  const std::vector<ModuleSpec> overlap{{kCore, 0, -1, 0},
                                        {kBrick, 0, 0, slot::kCoreFront},
                                        {kBrick, 0, 1, slot::kBrickLeft},
                                        {kHinge, 0, 0, slot::kCoreLeft},
                                        {kBrick, 0, 3, slot::kHingeAttachment}};
  const Body crowded = Body::fromSpecs(overlap, kMaxModules);
  EXPECT_DOUBLE_EQ(lamarck::morphologicalTraits(crowded).coverage, 5.0 / 6.0);  // 5 / (2 * 3 * 1)
  EXPECT_DOUBLE_EQ(authorsMeasures(crowded).coverage, 1.25);                    // 5 / (2 * 2 * 1)
}

TEST(AuthorsCode, StoredProportionIsThreeDimensional) {
  // _optimizer.py:720-728 stores min(d, w, h) / max(d, w, h): 1 / 3 for the flat 3 x 3 "+".
  const Body body = Body::fromSpecs(kPlus, kMaxModules);
  EXPECT_DOUBLE_EQ(authorsMeasures(body).stored_proportion, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(authorsMeasures(body).proportion_2d, 1.0);
  EXPECT_DOUBLE_EQ(lamarck::morphologicalTraits(body).proportion, 1.0);
}

TEST(AuthorsCode, Revolve2CopySymmetryIgnoresWhereTheCoreIs) {
  // C H H along +x, nothing behind the core. The Revolve2 copy compares x = 1 with x = -1, which Python reads as
  // the last cell, x = 2: another hinge.
  const std::vector<ModuleSpec> chain{
      {kCore, 0, -1, 0}, {kHinge, 0, 0, slot::kCoreFront}, {kHinge, 0, 1, slot::kHingeAttachment}};
  const Body body = Body::fromSpecs(chain, kMaxModules);
  const AuthorsMeasures authors = authorsMeasures(body);
  ASSERT_TRUE(authors.revolve2_yz_symmetry.has_value());
  EXPECT_DOUBLE_EQ(*authors.revolve2_yz_symmetry, 1.0);  // 2 / 2
  EXPECT_DOUBLE_EQ(authors.yz_symmetry, 0.0);
  EXPECT_DOUBLE_EQ(lamarck::morphologicalTraits(body).yz_symmetry, 0.0);
  // B B B C B along +x, the core at x index 3 of 5: the copy's offset 2 reads index 5, past the end (IndexError).
  const std::vector<ModuleSpec> tail{{kCore, 0, -1, 0},
                                     {kBrick, 0, 0, slot::kCoreFront},
                                     {kBrick, 0, 0, slot::kCoreBack},
                                     {kBrick, 0, 2, slot::kBrickFront},
                                     {kBrick, 0, 3, slot::kBrickFront}};
  const Body tailed = Body::fromSpecs(tail, kMaxModules);
  EXPECT_FALSE(authorsMeasures(tailed).revolve2_yz_symmetry.has_value());
  EXPECT_DOUBLE_EQ(authorsMeasures(tailed).yz_symmetry, 0.5);  // of the 4 off x = 0, the bricks at x = +-1
  EXPECT_DOUBLE_EQ(lamarck::morphologicalTraits(tailed).yz_symmetry, 0.5);
}

TEST(AuthorsCode, JointsAreEffectiveJointsNotRelativeHinges) {
  // The stored rel_num_hinges (MM:613-615) is hinges / m; the paper's joints count the hinges attached on both sides.
  const MorphologicalTraits plus = traitsOf(kPlus);
  EXPECT_DOUBLE_EQ(authorsMeasures(Body::fromSpecs(kPlus, kMaxModules)).rel_num_hinges, 0.8);  // 4 / 5
  EXPECT_DOUBLE_EQ(static_cast<double>(plus.hinge_count) / plus.module_count, 0.8);
  EXPECT_DOUBLE_EQ(plus.joints, 0.0);  // 0 / 3
  EXPECT_DOUBLE_EQ(traitsOf(snake(5)).joints, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(authorsMeasures(Body::fromSpecs(snake(5), kMaxModules)).rel_num_hinges, 0.4);  // 2 / 5
}

// -------------------------------------------------------------------------------------------------------------------

TEST(MorphologicalTraits, RandomBodiesStayInRangeAndAgreeWhereTheAuthorsAreRight) {
  std::mt19937 rng(20180401);
  std::uniform_int_distribution<int> modules(1, 15);
  int accepted = 0;
  int on_a_right_authors_grid = 0;
  while (accepted < 2000) {
    std::optional<Body> body;
    try {
      body = Body::fromSpecs(randomSpecs(rng, modules(rng)), kMaxModules);
    } catch (const std::invalid_argument&) {
      continue;  // two modules in one cell
    }
    ++accepted;
    const MorphologicalTraits t = lamarck::morphologicalTraits(*body);
    for (const double trait : {t.branching, t.limbs, t.length_of_limbs, t.coverage, t.joints, t.proportion, t.symmetry,
                               t.xy_symmetry, t.xz_symmetry, t.yz_symmetry}) {
      EXPECT_GE(trait, 0.0);
      EXPECT_LE(trait, 1.0);
    }
    EXPECT_DOUBLE_EQ(t.size, static_cast<double>(body->size()));
    EXPECT_EQ(t.module_count, 1 + t.brick_count + t.hinge_count);
    expectAgreement(*body);
    on_a_right_authors_grid += authorsGridIsRight(*body, authorsMeasures(*body)) ? 1 : 0;
    if (::testing::Test::HasFailure()) {
      break;
    }
  }
  EXPECT_GT(on_a_right_authors_grid, 200);  // enough bodies to compare the grid traits on
}
