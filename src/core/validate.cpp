#include "core/validate.hpp"

#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"

namespace dustsim {

std::string format_value(double v) { return fmt::format("{:g}", v); }

std::optional<double> parse_number(const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

static void require_finite(const std::string& key, double v) {
  if (!std::isfinite(v)) throw InputError(key, format_value(v), "must be a finite number");
}

std::string quoted_choices(const std::vector<std::string>& choices) {
  std::string s;
  for (std::size_t c = 0; c < choices.size(); ++c)
    s += (c == 0 ? "" : c + 1 == choices.size() ? " or " : ", ") + ("\"" + choices[c] + "\"");
  return s;
}

void require_positive(const std::string& key, double v, const std::string& unit) {
  require_finite(key, v);
  if (!(v > 0.0)) throw InputError(key, format_value(v), "must be > 0 (" + unit + ")");
}

void require_non_negative(const std::string& key, double v, const std::string& unit) {
  require_finite(key, v);
  if (!(v >= 0.0)) throw InputError(key, format_value(v), "must be >= 0 (" + unit + ")");
}

void require_in_half_open(const std::string& key, double v, double lo, double hi) {
  require_finite(key, v);
  if (!(v >= lo && v < hi))
    throw InputError(key, format_value(v), fmt::format("must be in [{:g}, {:g})", lo, hi));
}

void require_in_closed(const std::string& key, double v, double lo, double hi) {
  require_finite(key, v);
  if (!(v >= lo && v <= hi))
    throw InputError(key, format_value(v), fmt::format("must be in [{:g}, {:g}]", lo, hi));
}

}  // namespace dustsim
