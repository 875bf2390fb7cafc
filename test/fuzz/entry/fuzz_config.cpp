// libFuzzer entry point of the config target.
#include <cstddef>
#include <cstdint>

#include "text_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lamarck_fuzz::fuzzConfig(data, size);
}
