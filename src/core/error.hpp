#pragma once
// The one error type a user sees: which input is wrong, its value, and what is allowed.
#include <stdexcept>
#include <string>

namespace dustsim {

// A value as the message shows it: whole up to kShownValueLength characters;
// longer, its first kShownValueLength and how long it is (a megabyte of text
// given as a value would otherwise fill the terminal).
inline constexpr std::size_t kShownValueLength = 200;
inline std::string shown_value(const std::string& value) {
  if (value.size() <= kShownValueLength) return value;
  return value.substr(0, kShownValueLength) + "... (" + std::to_string(value.size()) + " characters)";
}

class InputError : public std::runtime_error {
 public:
  InputError(std::string key, std::string value, std::string allowed)
      : std::runtime_error(key + " = " + shown_value(value) + ": " + allowed),
        key_(std::move(key)), value_(std::move(value)), allowed_(std::move(allowed)) {}

  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& allowed() const { return allowed_; }

 private:
  std::string key_, value_, allowed_;
};

}  // namespace dustsim
