// Fuzz targets over the YAML text the suite reads: robot files and configuration files.
#pragma once

#include <cstddef>
#include <cstdint>

namespace lamarck_fuzz {

/// Bytes as YAML -> parseRobotFile -> Body::fromSpecs -> (a valid body) exerciseBody and a
/// round trip through robotFileToYaml. Returns 0. Aborts, or lets an exception escape, only on
/// a finding: parseRobotFile may throw std::runtime_error, Body::fromSpecs std::invalid_argument.
int fuzzRobotFile(const std::uint8_t* data, std::size_t size);

/// Bytes as YAML -> parseConfig -> (a valid configuration) configToYaml -> parseConfig again.
/// Returns 0; parseConfig may throw std::runtime_error.
int fuzzConfig(const std::uint8_t* data, std::size_t size);

}  // namespace lamarck_fuzz
