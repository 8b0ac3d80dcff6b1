#pragma once
// The constants a material gives two like grains under the contact law
// (docs/model.md, "Derived constants"), from the terms' own formulas.
#include <array>

#include "core/material.hpp"

namespace dustsim {

// Constants derived once from a Material for two like grains (docs/model.md, "Derived constants").
struct DerivedConstants {
  double grain_mass;           // m = 4/3 pi R^3 rho [kg]
  double moment_of_inertia;    // I = 2/5 m R^2 [kg m^2]
  double reduced_radius;       // R_red = R/2 [m]
  double reduced_modulus;      // M [Pa]
  double shear_modulus;        // G [Pa]
  double adhesion_force;       // f_adh = 4 pi R_red gamma [N]
  double equilibrium_overlap;  // delta_equ = (9 pi^2 gamma^2 R_red / M^2)^(1/3) [m]
  double rolling_torque_cap;   // D_r = 2 f_adh xi [N m]
  double twisting_torque_cap_equ;  // D_t = G a^3/(3 pi) at delta_equ [N m]
  double sliding_force_cap_equ;    // f_slide = G pi a^2 / 2 at delta_equ [N]
  double rolling_energy;       // E_roll = 6 pi^2 xi gamma R_red [J]
  std::array<double, 2> yield_strengths;  // J for v_plast [Pa]: 6e9 and 9e9
  std::array<double, 2> v_plast;  // 3.19 (2^5 J^5 R_red^3 / (M^4 m))^(1/2) [m/s]
  double hertz_contact_time_1ms;  // elastic Hertz contact duration at 1 m/s [s]
  double oscillation_period;      // period of small normal oscillations about delta_equ [s]
  double sound_speed_factor;      // (2R - delta_equ) sqrt(6 gamma / (R^3 rho)) [m/s]: v_sound = (1 - 2/n_c)
                                  // times this, n_c the contacts in the two clusters (Paszun & Dominik 2008)
};

DerivedConstants derive(const Material& mat);

// Duration of an elastic Hertz contact of two like grains at relative speed v:
// t_c = 2.9432 delta_max / v, delta_max = (5 m_eff v^2 / (4 k))^(2/5),
// k = 4/3 M sqrt(R_red), m_eff = m/2 (Landau & Lifshitz; Johnson, Contact Mechanics).
double hertz_contact_time(const Material& mat, double relative_speed);

// Granular sound speed v_sound = (1 - 2/n_c) (2 R - delta_equ) sqrt(6 gamma / (R^3 rho)),
// n_c the number of contacts in the two clusters (Paszun & Dominik 2008), as
// Ringl et al. (2012) print it (eq. 10): 19.86 m/s at gamma = 0.025 with their
// n_c = 2 x 7475 (docs/model.md, "Derived constants").
double sound_speed(const Material& mat, double contacts);

// n_c of the reference study's two clusters of 7200 grains: 2 x 7475
// (Ringl et al. 2012, section 2), the n_c of its printed v_sound.
inline constexpr double kReferenceContacts = 2 * 7475.0;

}  // namespace dustsim
