#pragma once
// The one error type a user sees: which input is wrong, its value, and what is allowed.
#include <stdexcept>
#include <string>

namespace dustsim {

class InputError : public std::runtime_error {
 public:
  InputError(std::string key, std::string value, std::string allowed)
      : std::runtime_error(key + " = " + value + ": " + allowed),
        key_(std::move(key)), value_(std::move(value)), allowed_(std::move(allowed)) {}

  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& allowed() const { return allowed_; }

 private:
  std::string key_, value_, allowed_;
};

}  // namespace dustsim
