#pragma once
// The shape shared by the three friction terms (SPEC 2.3-2.5): a resistance
// linear in the rate at low rates, capped at a yield value,
//   r(u) = -min(eta |u|, cap) u / |u|,   r(0) = 0.
#include <algorithm>

#include "core/vec3.hpp"

namespace dustsim {

inline Vec3 capped_linear_resistance(const Vec3& rate, double eta, double cap) {
  const double speed = norm(rate);
  if (speed == 0.0) return {};
  const double magnitude = std::min(eta * speed, cap);
  return rate * (-magnitude / speed);
}

}  // namespace dustsim
