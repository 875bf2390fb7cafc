// libFuzzer entry point of the robot_body_message target.
#include <cstddef>
#include <cstdint>

#include "messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lamarck_fuzz::fuzzRobotBodyMessage(data, size);
}
