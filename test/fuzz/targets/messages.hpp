// Fuzz targets over the messages the sim server decodes: the bytes of a serialized
// lamarck_msgs/RobotBody or lamarck_msgs/Evaluate request, deserialized as roscpp does, then
// converted and validated as the server does before it simulates anything.
#pragma once

#include <cstddef>
#include <cstdint>

namespace lamarck_fuzz {

/// Bytes -> RobotBody -> bodyFromMsg -> (a valid body) exerciseBody. Returns 0. Aborts, or lets
/// an exception escape, only on a finding.
int fuzzRobotBodyMessage(const std::uint8_t* data, std::size_t size);

/// Bytes -> Evaluate request -> bodyFromMsg, taskFromMsg, validateTask and checkWeights of each
/// brain against the body's CPG layout. Returns 0, as above.
int fuzzEvaluateRequest(const std::uint8_t* data, std::size_t size);

/// Whether the vector lengths the bytes declare fit in the bytes (each element takes at least
/// its smallest wire size). roscpp resizes a vector to its declared length before it reads the
/// elements, so a few bytes that declare 2^32 - 1 modules make it allocate some 100 GB; the
/// targets skip such inputs (docs/fuzzing.md). Exposed for its test.
bool robotBodyLengthsFit(const std::uint8_t* data, std::size_t size);
bool evaluateRequestLengthsFit(const std::uint8_t* data, std::size_t size);

}  // namespace lamarck_fuzz
