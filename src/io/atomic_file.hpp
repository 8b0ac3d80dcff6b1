#pragma once
// Writing files so that a crash never leaves a half-written file under the final
// name: write to "<path>.tmp.<pid>", flush, close, then rename over the target.
#include <functional>
#include <ostream>
#include <string>

namespace dustsim {

// Calls write(stream) on a temporary file next to `path`, then renames it to
// `path`. Throws std::runtime_error naming the path if anything fails (the
// temporary is removed, the old `path`, if any, is left untouched).
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);
void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace dustsim
