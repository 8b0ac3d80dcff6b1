// libFuzzer target: arbitrary bytes as a LAMMPS text dump (dustsim analyze's
// reader of .dump files), every frame index from the first to the last.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "io/lammps_dump.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const long frame : {0L, -1L}) {
    try {
      (void)dustsim::parse_lammps_dump(text, "fuzz", frame, 2000.0);
    } catch (const dustsim::InputError&) {
    }
  }
  return 0;
}
