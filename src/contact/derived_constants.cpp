#include "contact/derived_constants.hpp"

#include <cmath>
#include <numbers>

#include "contact/adhesion.hpp"
#include "contact/geometry.hpp"
#include "contact/normal_hertz.hpp"
#include "contact/rolling.hpp"
#include "contact/sliding.hpp"
#include "contact/twisting.hpp"
#include "core/sphere.hpp"

namespace dustsim {

using std::numbers::pi;

double hertz_contact_time(const Material& mat, double relative_speed) {
  const double m = sphere_mass(mat.grain_radius, mat.density);
  const double m_eff = m / 2.0;
  const double r_red = mat.grain_radius / 2.0;
  const double k = normal_hertz::stiffness(mat) * std::sqrt(r_red);
  const double delta_max = std::pow(5.0 * m_eff * relative_speed * relative_speed / (4.0 * k), 0.4);
  return 2.9432 * delta_max / relative_speed;
}

double sound_speed(const Material& mat, double contacts) {
  return (1.0 - 2.0 / contacts) * derive(mat).sound_speed_factor;
}

DerivedConstants derive(const Material& mat) {
  DerivedConstants d{};
  const double r = mat.grain_radius;
  d.grain_mass = sphere_mass(r, mat.density);
  d.moment_of_inertia = sphere_moment_of_inertia(d.grain_mass, r);
  d.reduced_radius = r / 2.0;
  d.reduced_modulus = mat.reduced_modulus();
  d.shear_modulus = mat.shear_modulus();
  // The caps from the force terms' own expressions (src/contact/).
  d.adhesion_force = adhesion::force(d.reduced_radius, adhesion::params(mat));
  const double g = mat.surface_energy, mm = d.reduced_modulus;
  d.equilibrium_overlap = std::cbrt(9.0 * pi * pi * g * g * d.reduced_radius / (mm * mm));
  d.rolling_torque_cap = rolling::cap(d.adhesion_force, rolling::cap_per_adhesion(mat));
  const double a_equ = contact_radius(d.equilibrium_overlap, d.reduced_radius);
  d.sliding_force_cap_equ = sliding::cap(a_equ, sliding::cap_per_area(mat));
  d.twisting_torque_cap_equ = twisting::cap(a_equ, twisting::cap_per_volume(mat));
  d.rolling_energy = rolling::rolling_energy(g, d.reduced_radius, mat.rolling_yield_distance);
  d.yield_strengths = {6e9, 9e9};
  for (int k = 0; k < 2; ++k) {
    const double j = d.yield_strengths[k];
    d.v_plast[k] = 3.19 * std::sqrt(32.0 * std::pow(j, 5) * std::pow(d.reduced_radius, 3) /
                                    (std::pow(mm, 4) * d.grain_mass));
  }
  d.hertz_contact_time_1ms = hertz_contact_time(mat, 1.0);
  // Small oscillations about delta_equ: stiffness d/d(delta) [4/3 M sqrt(R_red) delta^(3/2)]
  // = 2 M sqrt(R_red delta_equ), effective mass m/2.
  const double k_equ = 2.0 * mm * std::sqrt(d.reduced_radius * d.equilibrium_overlap);
  d.oscillation_period = 2.0 * pi * std::sqrt(0.5 * d.grain_mass / k_equ);
  d.sound_speed_factor = (2.0 * r - d.equilibrium_overlap) * std::sqrt(6.0 * g / (r * r * r * mat.density));
  return d;
}

}  // namespace dustsim
