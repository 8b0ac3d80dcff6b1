#pragma once
// The mass of a solid sphere, m = 4/3 pi r^3 rho [kg], for radius r [m] and
// density rho [kg/m^3]: the one expression every grain mass comes from.
#include <numbers>

namespace dustsim {

inline double sphere_mass(double radius, double density) {
  return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density;
}

// The moment of inertia of a solid sphere about a diameter, I = 2/5 m r^2
// [kg m^2], for mass m [kg] and radius r [m].
inline double sphere_moment_of_inertia(double mass, double radius) { return 0.4 * mass * radius * radius; }

}  // namespace dustsim
