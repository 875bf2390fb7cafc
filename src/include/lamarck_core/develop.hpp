// Development of a body from its CPPN genome (docs/reference.md, "Body genotype").
//
// Breadth-first from the core at the origin. Each module, in the order it was added, has its
// open slots queried in turn (the core's in cppn.core_slot_order, by default the original
// code's front, left, back, right; brick front, left, right; hinge attachment). A slot's grid
// cell is the parent's cell plus the slot's direction; if the cell is taken, that branch ends.
// Otherwise the cell is claimed (it stays claimed even if the CPPN then says "empty") and the
// CPPN is asked with (1, x, y, z, chain length = tree depth of the new module), the cell given in
// the original code's frame (core's front -y, left +x: the grid cell (x, y, z) of the body is
// queried as (y, -x, z)). The module type is the highest (cppn.output_choice "highest", the
// paper) or the lowest ("lowest", the original code) of (empty, brick, hinge), the rotation
// likewise of (rotation 0, rotation 90), ties going to the first. Development stops once
// RobotConfig::max_modules modules exist. As in the original, a hinge may sit straight above or
// below the core (2D cell (0, 0)); its brain genes are the core cell's. The same genome always
// develops the same body.
#pragma once

#include <vector>

#include "lamarck_core/body.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/cppn_genome.hpp"

namespace lamarck {

/// The developed modules in the order Body::fromSpecs gives them (breadth-first by slot index,
/// the core first). Throws std::invalid_argument if max_modules < 1.
std::vector<ModuleSpec> developSpecs(const CppnGenome& genome, const RobotConfig& robot, const CppnConfig& cppn);

/// The developed body (its specs: Body::specs(), equal to developSpecs()).
Body developBody(const CppnGenome& genome, const RobotConfig& robot, const CppnConfig& cppn);

}  // namespace lamarck
