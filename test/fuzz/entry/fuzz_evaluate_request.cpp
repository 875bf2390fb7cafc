// libFuzzer entry point of the evaluate_request target.
#include <cstddef>
#include <cstdint>

#include "messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lamarck_fuzz::fuzzEvaluateRequest(data, size);
}
