// libFuzzer target: arbitrary text as a configuration file. Any input must end
// in a valid Config or an InputError / TOML parse error, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "io/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    dustsim::Config c = dustsim::read_config(toml::parse(text));
    (void)dustsim::to_toml_text(c);
  } catch (const toml::parse_error&) {
  } catch (const dustsim::InputError&) {
  }
  return 0;
}
