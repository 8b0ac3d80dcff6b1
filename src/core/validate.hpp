#pragma once
// Range checks that throw InputError with the key, the value and what is allowed.
#include <optional>
#include <string>
#include <vector>

namespace dustsim {

std::string format_value(double v);

// The number a whole text spells (std::stod's syntax: inf and nan too);
// nullopt where any of it is not part of one.
std::optional<double> parse_number(const std::string& text);

// The allowed values as an error message writes them: "a", "b" or "c".
std::string quoted_choices(const std::vector<std::string>& choices);

void require_positive(const std::string& key, double v, const std::string& unit);
void require_non_negative(const std::string& key, double v, const std::string& unit);
// lo <= v < hi
void require_in_half_open(const std::string& key, double v, double lo, double hi);
// lo <= v <= hi
void require_in_closed(const std::string& key, double v, double lo, double hi);

}  // namespace dustsim
