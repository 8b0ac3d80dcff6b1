#pragma once
// A scratch file path for a test, in the system's temporary folder.
#include <filesystem>
#include <string>

namespace dustsim::test {

inline std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("dustsim-test-" + name)).string();
}

}  // namespace dustsim::test
