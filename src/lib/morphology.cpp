#include "lamarck_core/morphology.hpp"

#include <algorithm>
#include <cstddef>
#include <map>

// Where this differs from the Lamarckian-vs-Darwinian code (git main of onerachel/Lamarckian_vs_Darwinian;
// darwinian_evolution/morphological_measures.py, "MM", is the file its optimizers import, the same as the
// lamarckian_evolution copy; core/revolve2/core/modular_robot/ holds the Revolve2 0.3.8 copy):
//  - length of limbs: MM:554 sets e_max = m - 2 - max(0, m - 2) = 0, so every body of 3 or more modules raises
//    ZeroDivisionError (the optimizers never ask for it). Here e_max = m - 2, the paper's, which the Revolve2
//    copy also gives (_morphological_measures.py:554, dividing by its line 481's max(0, m - 2)).
//  - limbs: MM:599 computes 2 (m - 6) / 3 by true division; the paper's l_max has 2 floor((m - 6) / 3), so
//    where (m - 6) mod 3 != 0 the code's l_max is too large (m = 7: 5.67, not 5) and no body reaches 1.
//  - joints: the code stores rel_num_hinges = hinges / m (MM:613-615), not the paper's effective joints;
//    that value is hinge_count / module_count here.
//  - proportion: the stored value is min(d, w, h) / max(d, w, h) (darwinian_evolution/_optimizer.py:720-728),
//    1 / max(d, w) for any flat body; the paper's (and MM:572-585's proportion_2d) is min(d, w) / max(d, w).
//  - grid: Body.to_grid drops the hinge's orientation when it places the hinge's child (_body.py:277), which it
//    puts one cell along the body's +x whichever way the hinge points. Coverage, proportion and symmetry use
//    Module::grid here, which follows the hinge, as _body.py's grid_position and the simulated robot do.
//  - symmetry: MM bounds the mirror offset by the core's distance to either side of the box (MM:181, 207, 233);
//    the Revolve2 copy does not (_morphological_measures.py:188, 213, 238), so for a core off the middle of the
//    box it compares cells through Python's negative indices, or runs off the grid.

namespace lamarck {

namespace {

/// count / most, and 0 when no body of this size could count any module (most == 0).
double relative(int count, int most) { return most > 0 ? static_cast<double>(count) / most : 0.0; }

/// Mirror symmetry about the plane through the core normal to `axis` (0 x, 1 y, 2 z): the share of the modules
/// off the plane whose mirror cell holds a module of the same type (the paper's symmetry, in 3D as MM:170-246
/// has it). 0 when every module lies on the plane.
double mirrorSymmetry(const std::map<GridPosition, ModuleType>& cells, std::size_t axis) {
  int off_plane = 0;
  int mirrored = 0;
  for (const auto& [cell, type] : cells) {
    if (cell[axis] == 0) {
      continue;
    }
    ++off_plane;
    GridPosition mirror = cell;
    mirror[axis] = -cell[axis];
    const auto found = cells.find(mirror);
    if (found != cells.end() && found->second == type) {
      ++mirrored;
    }
  }
  return relative(mirrored, off_plane);
}

}  // namespace

MorphologicalTraits morphologicalTraits(const Body& body) {
  MorphologicalTraits traits;
  const int m = static_cast<int>(body.size());
  traits.module_count = m;

  std::map<GridPosition, ModuleType> cells;
  GridPosition low = body.module(0).grid;
  GridPosition high = low;
  for (const Module& module : body.modules()) {
    const int children = static_cast<int>(module.children.size());
    if (module.type == ModuleType::kBrick) {
      ++traits.brick_count;
    } else if (module.type == ModuleType::kHinge) {
      ++traits.hinge_count;
      // An effective joint is attached to modules on both sides: its parent and its child.
      if (children == 1) {
        ++traits.joint_count;
      }
    }
    // Branching counts the core and the bricks with every slot filled; a hinge's one slot does not branch.
    if (module.type != ModuleType::kHinge && children == slotCount(module.type)) {
      ++traits.branching_count;
    }
    // The connections of a module other than the core: its parent and its children.
    if (module.type != ModuleType::kCore) {
      if (children == 0) {
        ++traits.limb_count;
      } else if (children == 1) {
        ++traits.extension_count;
      }
    }
    cells.emplace(module.grid, module.type);
    for (std::size_t k = 0; k < 3; ++k) {
      low[k] = std::min(low[k], module.grid[k]);
      high[k] = std::max(high[k], module.grid[k]);
    }
  }

  // b_max: a filled core takes 4 more modules and each further filled brick 3 (a chain C-B-B-... with its sides
  // filled), so floor((m - 2) / 3); and no more than the core and the bricks there are (MM:364-368).
  traits.branching_max = std::min(std::max(0, (m - 2) / 3), 1 + traits.brick_count);
  // l_max: up to m = 5 every module but the core can be a leaf on the core's sides; from m = 6 on, of every 3
  // more modules one is a brick that a leaf had to become and 2 are leaves on it (the paper; see MM:599 above).
  traits.limb_max = m >= 6 ? 2 * ((m - 6) / 3) + (m - 6) % 3 + 4 : m - 1;
  // e_max, j_max: the chain C-M-...-M, in which every module but the core and the last has two connections.
  traits.extension_max = m >= 3 ? m - 2 : 0;
  traits.joint_max = m >= 3 ? m - 2 : 0;

  traits.depth = high[0] - low[0] + 1;
  traits.width = high[1] - low[1] + 1;
  traits.height = high[2] - low[2] + 1;

  traits.branching = relative(traits.branching_count, traits.branching_max);
  traits.limbs = relative(traits.limb_count, traits.limb_max);
  traits.length_of_limbs = relative(traits.extension_count, traits.extension_max);
  traits.coverage = relative(m, traits.depth * traits.width * traits.height);
  traits.joints = relative(traits.joint_count, traits.joint_max);
  traits.proportion = relative(std::min(traits.depth, traits.width), std::max(traits.depth, traits.width));
  traits.size = static_cast<double>(m);

  traits.yz_symmetry = mirrorSymmetry(cells, 0);
  traits.xz_symmetry = mirrorSymmetry(cells, 1);
  traits.xy_symmetry = mirrorSymmetry(cells, 2);
  traits.symmetry = std::max({traits.xy_symmetry, traits.xz_symmetry, traits.yz_symmetry});
  return traits;
}

MorphologicalTraits meanTraits(const std::vector<const MorphologicalTraits*>& traits) {
  MorphologicalTraits mean;
  if (traits.empty()) {
    return mean;
  }
  const auto n = static_cast<double>(traits.size());
  for (const MorphologicalTraits* t : traits) {
    mean.branching += t->branching / n;
    mean.limbs += t->limbs / n;
    mean.length_of_limbs += t->length_of_limbs / n;
    mean.coverage += t->coverage / n;
    mean.joints += t->joints / n;
    mean.proportion += t->proportion / n;
    mean.size += t->size / n;
    mean.symmetry += t->symmetry / n;
    mean.xy_symmetry += t->xy_symmetry / n;
    mean.xz_symmetry += t->xz_symmetry / n;
    mean.yz_symmetry += t->yz_symmetry / n;
  }
  return mean;
}

}  // namespace lamarck
