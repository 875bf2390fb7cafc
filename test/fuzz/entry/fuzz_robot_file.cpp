// libFuzzer entry point of the robot_file target.
#include <cstddef>
#include <cstdint>

#include "text_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lamarck_fuzz::fuzzRobotFile(data, size);
}
