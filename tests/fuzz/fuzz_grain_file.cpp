// libFuzzer target: arbitrary bytes as a grain file (clusters, states).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/grain_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    (void)dustsim::read_grain_stream(in, "fuzz");
  } catch (const dustsim::InputError&) {
  }
  return 0;
}
