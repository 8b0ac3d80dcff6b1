// libFuzzer target: arbitrary bytes as a checkpoint.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "io/checkpoint.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)dustsim::parse_checkpoint(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const dustsim::InputError&) {
  }
  return 0;
}
