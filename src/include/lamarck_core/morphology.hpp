// The eight morphological traits of Miras, Haasdijk, Glette and Eiben (2018), "Search space analysis of
// evolvable robot morphologies" (EvoApplications, LNCS 10784), as the Lamarckian-vs-Darwinian code computes
// them (darwinian_evolution/morphological_measures.py of onerachel/Lamarckian_vs_Darwinian) where that code
// is right, and as the paper defines them where it is not (morphology.cpp lists each difference).
//
// m is the number of modules, the core included. Grid cells are Module::grid (front +x, left +y, up +z), so a
// hinge's child continues along the hinge's own axis.
#pragma once

#include <vector>

#include "lamarck_core/body.hpp"

namespace lamarck {

struct MorphologicalTraits {
  // The traits. Each is in [0, 1] except size; a ratio whose maximum is 0 is 0.
  double branching = 0.0;        ///< B = b / b_max: modules with every slot filled, relative to the most possible.
  double limbs = 0.0;            ///< L = l / l_max: modules with a single connection, relative to the most possible.
  double length_of_limbs = 0.0;  ///< E = e / e_max: modules with exactly two connections, relative to the most.
  double coverage = 0.0;         ///< C = m / (depth * width * height): the share of the bounding box filled.
  double joints = 0.0;           ///< J = j / j_max: effective joints (hinges with a child), relative to the most.
  double proportion = 0.0;       ///< P = min(depth, width) / max(depth, width), the footprint in the x-y plane.
  double size = 0.0;             ///< S = m, the raw count (divided by the module limit: Miras' relative size).
  double symmetry = 0.0;         ///< Sym = the largest of the three mirror symmetries below.

  // Mirror symmetries about the planes through the core: the share of the modules off the plane whose mirror
  // cell holds a module of the same type (0 when no module is off the plane).
  double xy_symmetry = 0.0;  ///< About the x-y plane (z -> -z, up/down).
  double xz_symmetry = 0.0;  ///< About the x-z plane (y -> -y, left/right).
  double yz_symmetry = 0.0;  ///< About the y-z plane (x -> -x, front/back).

  // The counts behind the traits.
  int module_count = 0;     ///< m
  int brick_count = 0;      ///< Bricks.
  int hinge_count = 0;      ///< Hinges; hinge_count / m is the Lamarckian-vs-Darwinian code's rel_num_hinges.
  int branching_count = 0;  ///< b: bricks with all 3 slots filled, plus 1 if all 4 core slots are filled.
  int branching_max = 0;    ///< b_max = min(max(0, floor((m - 2) / 3)), 1 + bricks).
  int limb_count = 0;       ///< l: bricks and hinges without a child.
  int limb_max = 0;         ///< l_max = 2 floor((m - 6) / 3) + (m - 6) mod 3 + 4 for m >= 6, else m - 1.
  int extension_count = 0;  ///< e: bricks and hinges with exactly one child (a parent and a child).
  int extension_max = 0;    ///< e_max = m - 2 for m >= 3, else 0.
  int joint_count = 0;      ///< j: hinges with a child (attached on both sides).
  int joint_max = 0;        ///< j_max = m - 2 for m >= 3, else 0.
  int depth = 0;            ///< Bounding box extent along x (front/back), in cells.
  int width = 0;            ///< Bounding box extent along y (left/right), in cells.
  int height = 0;           ///< Bounding box extent along z (up/down), in cells.
};

/// All traits and counts of a body.
MorphologicalTraits morphologicalTraits(const Body& body);

/// The eight traits and the three symmetries averaged field by field (the counts stay 0).
MorphologicalTraits meanTraits(const std::vector<const MorphologicalTraits*>& traits);

}  // namespace lamarck
