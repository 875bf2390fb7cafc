// What the fuzz targets do with a body that passed validation: every consumer of a Body that
// needs no physics (the CPG layout, the MJCF text, the morphological traits, the labelled trees
// of the tree edit distance), with the invariants their headers promise checked. A broken
// invariant aborts, which the fuzzer and the corpus test both report.
#pragma once

#include <string>
#include <vector>

#include "lamarck_core/body.hpp"

namespace lamarck_fuzz {

/// The module limit the targets pass to Body::fromSpecs: larger than any configuration of the
/// suite uses, small enough that the quadratic and quartic consumers stay fast.
constexpr int kMaxModules = 40;

/// Aborts with a message on stderr unless `ok`.
void require(bool ok, const char* what);

/// Runs every consumer over a valid body and checks their invariants. `brain` is checked
/// against the body's CPG layout (a mismatch is a finding of the input, not an error).
void exerciseBody(const lamarck::Body& body, const std::vector<double>& brain);

/// Body::fromSpecs, then exerciseBody on success. A std::invalid_argument (the documented
/// rejection) returns false; anything else escapes.
bool buildAndExercise(const std::vector<lamarck::ModuleSpec>& specs, const std::vector<double>& brain);

}  // namespace lamarck_fuzz
