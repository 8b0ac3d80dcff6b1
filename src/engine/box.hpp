#pragma once
// A periodic cubic box [0, L)^3 with the minimum-image convention.
#include <cmath>

#include "core/vec3.hpp"

namespace dustsim {

struct Box {
  double side;  // L [m]

  // The shortest periodic image of a separation vector: d - L round(d / L).
  Vec3 minimum_image(const Vec3& d) const {
    return {d.x - side * std::nearbyint(d.x / side), d.y - side * std::nearbyint(d.y / side),
            d.z - side * std::nearbyint(d.z / side)};
  }
  // A coordinate folded into [0, L).
  double fold(double x) const {
    double f = x - side * std::floor(x / side);
    return f >= side ? 0.0 : f;  // guards x/side rounding up to the next integer
  }
};

}  // namespace dustsim
