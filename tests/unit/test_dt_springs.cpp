// The sliding, rolling and twisting springs of the jkr-dt law
// (contact/dt_springs.hpp; docs/model.md, "The jkr-dt law"; Wada et al. 2007):
// constants, the force and torques as gradients of the spring energy, angular
// momentum, the yield at the critical displacements and the rolling energy.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "contact/dt_springs.hpp"
#include "contact/jkr.hpp"
#include "contact/rolling.hpp"
#include "core/material.hpp"

namespace dustsim {
namespace {

using std::numbers::pi;

const Material kSilica = silica_printed();  // gamma = 0.05 J/m^2, the values quoted below
const double kR = kSilica.grain_radius;      // R_i = R_j [m]
const double kRed = kR / 2.0;                // R_red [m]
const double kXiCrit = 8e-10;                // Wada et al.'s critical rolling displacement [m]
const jkr::Scales kJkr = jkr::Scales::of(kRed, kSilica.reduced_modulus(), kSilica.surface_energy);
const dominik_tielens::Params kSprings = dominik_tielens::Params::of(
    kSilica.shear_modulus(), kSilica.poisson_ratio, kJkr.equilibrium_radius, kJkr.pull_off_force, kRed, kXiCrit);
const Vec3 kNormal{0, 0, 1};                 // from j to i
const double kDistance = 2.0 * kR - kJkr.equilibrium_overlap();

// Turns a unit vector by a small rotation vector theta [rad] (exact: Rodrigues).
Vec3 rotated(const Vec3& v, const Vec3& theta) {
  const double angle = norm(theta);
  if (angle == 0.0) return v;
  return rotation_about(theta / angle, angle) * v;
}

// A unit pointer n moved by c and renormalised.
Vec3 shifted(const Vec3& n, const Vec3& c) { return (n + c) / norm(n + c); }

// turned(): a pointer turned with its grain's spin is the exact rotation to
// third order in |w| dt, and stays a unit vector to round-off over many
// steps without a square root (its renormalisation is one Newton step):
// 1e5 steps at |w| dt from 1e-6 to 1e-2 leave | |n| - 1 | under 4 ulp, and a
// pointer put 1e-6 off unit length comes back to it in two steps.
TEST(DtSprings, TurnedPointersRotateAndStayUnit) {
  const double dt = 5e-11;
  const Vec3 axis = unit(Vec3{0.3, -0.5, 0.8});
  for (const double w_dt : {1e-6, 1e-4, 1e-3, 1e-2}) {
    const Vec3 spin = (w_dt / dt) * axis;
    const Vec3 n0 = unit(Vec3{1.0, 0.2, -0.4});
    const Vec3 one = dominik_tielens::turned(n0, spin, dt);
    // The second-order step misses the rotation by (|w| dt)^3 / 6 of its length.
    EXPECT_LT(norm(one - rotated(n0, dt * spin)), 0.2 * w_dt * w_dt * w_dt + 4e-16) << w_dt;
    Vec3 n = n0;
    double worst = 0.0;
    for (int k = 0; k < 100000; ++k) {
      n = dominik_tielens::turned(n, spin, dt);
      worst = std::max(worst, std::abs(norm(n) - 1.0));
    }
    EXPECT_LT(worst, 4.0 * 2.2e-16) << w_dt;
    // It turned about the axis only: its component along the spin is kept,
    // but for the scheme's own error: n' keeps n's axial part and is longer
    // by (|w| dt)^4 / 8, which its normalisation takes from every part.
    EXPECT_NEAR(dot(n, axis), dot(n0, axis), 1e5 * std::pow(w_dt, 4) / 8.0 * 1.1 + 1e-10) << w_dt;
  }
  const Vec3 off = (1.0 + 1e-6) * unit(Vec3{0.0, 0.6, 0.8});
  const Vec3 back = dominik_tielens::turned(dominik_tielens::turned(off, Vec3{}, dt), Vec3{}, dt);
  EXPECT_LT(std::abs(norm(back) - 1.0), 4.0 * 2.2e-16);
}

// A contact whose pointers have turned away from the formed state: sliding,
// rolling and twisting springs all loaded, below their critical values.
dominik_tielens::State loaded_state() {
  dominik_tielens::State s = dominik_tielens::State::formed(kNormal);
  s.pointer_i = rotated(s.pointer_i, {1.1e-4, -0.4e-4, 0.3e-4});
  s.pointer_j = rotated(s.pointer_j, {-0.2e-4, 0.5e-4, -0.7e-4});
  s.twist = 0.3 * kSprings.twisting_critical;
  return s;
}

TEST(DominikTielens, ConstantsAreWadasClosedForms) {
  const double g = kSilica.shear_modulus(), nu = kSilica.poisson_ratio, a0 = kJkr.equilibrium_radius;
  EXPECT_NEAR(kSprings.sliding_stiffness / (8.0 * g / (2.0 * (2.0 - nu)) * a0), 1.0, 1e-14);
  EXPECT_NEAR(kSprings.rolling_stiffness / (12.0 * pi * kSilica.surface_energy), 1.0, 1e-14);
  EXPECT_NEAR(kSprings.twisting_stiffness / (16.0 / 3.0 * (g / 2.0) * a0 * a0 * a0), 1.0, 1e-14);
  EXPECT_NEAR(kSprings.sliding_critical / ((2.0 - nu) * a0 / (16.0 * pi)), 1.0, 1e-14);
  EXPECT_EQ(kSprings.rolling_critical, kXiCrit);
  EXPECT_NEAR(kSprings.twisting_critical, 1.0 / (16.0 * pi), 1e-17);
  // E_roll = 6 pi^2 gamma R_red xi_crit (Dominik & Tielens 1995; Wada et al. 2007).
  // The springs' k_r xi_crit (pi / 2) R_red is that E_roll.
  EXPECT_NEAR(kSprings.rolling_stiffness * kXiCrit * 0.5 * pi * kRed /
                  rolling::rolling_energy(kSilica.surface_energy, kRed, kXiCrit),
              1.0, 1e-14);
}

TEST(DominikTielens, AFormedContactHasNoDisplacementAndNoLoad) {
  const dominik_tielens::State s = dominik_tielens::State::formed(kNormal);
  const auto d = dominik_tielens::displacements(s, kNormal, kR, kR, kRed);
  EXPECT_EQ(norm(d.sliding), 0.0);
  EXPECT_EQ(norm(d.rolling), 0.0);
  EXPECT_EQ(d.twist, 0.0);
  const auto l = dominik_tielens::loads(s, kSprings, kNormal, kDistance, kR, kR, kRed);
  EXPECT_EQ(norm(l.force_i) + norm(l.torque_i) + norm(l.torque_j), 0.0);
}

// The force is -dU/dx_i (U depends on x_i through n) and each torque
// -dU/dtheta (a pointer turned with its grain), checked by central
// differences (step 1e-4 of the displacements: truncation ~1e-8, round-off
// ~1e-9 of the load), for grains of R and 1.7 R; the twist enters only
// through phi, not through n.
TEST(DominikTielens, ForceAndTorquesAreGradientsOfTheSpringEnergy) {
  const dominik_tielens::State s = loaded_state();
  const double rj = 1.7 * kR, red = kR * rj / (kR + rj);
  const double distance = kR + rj - kJkr.equilibrium_overlap();
  const Vec3 xj{0, 0, 0};
  const Vec3 xi = distance * kNormal;
  const auto energy_at = [&](const dominik_tielens::State& st, const Vec3& pos_i) {
    const Vec3 n = (pos_i - xj) / norm(pos_i - xj);
    return dominik_tielens::energy(st, kSprings, n, kR, rj, red);
  };
  const auto l = dominik_tielens::loads(s, kSprings, kNormal, distance, kR, rj, red);
  const double h = 1e-4 * kSprings.sliding_critical;
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a) {
    const double f = -(energy_at(s, xi + h * axes[a]) - energy_at(s, xi - h * axes[a])) / (2.0 * h);
    EXPECT_NEAR(l.force_i[a], f, 1e-7 * norm(l.force_i)) << "force component " << a;
    const double dtheta = h / rj;
    dominik_tielens::State plus = s, minus = s;
    plus.pointer_i = rotated(s.pointer_i, dtheta * axes[a]);
    minus.pointer_i = rotated(s.pointer_i, -dtheta * axes[a]);
    double t_no_twist = -(energy_at(plus, xi) - energy_at(minus, xi)) / (2.0 * dtheta);
    t_no_twist -= kSprings.twisting_stiffness * s.twist * kNormal[a];  // -dU/dphi along n
    EXPECT_NEAR(l.torque_i[a], t_no_twist, 1e-7 * norm(l.torque_i)) << "torque_i component " << a;
    plus = s, minus = s;
    plus.pointer_j = rotated(s.pointer_j, dtheta * axes[a]);
    minus.pointer_j = rotated(s.pointer_j, -dtheta * axes[a]);
    double tj = -(energy_at(plus, xi) - energy_at(minus, xi)) / (2.0 * dtheta);
    tj += kSprings.twisting_stiffness * s.twist * kNormal[a];
    EXPECT_NEAR(l.torque_j[a], tj, 1e-7 * norm(l.torque_j)) << "torque_j component " << a;
  }
}

// Each spring's own loads (loads_by_spring, with which the losses are
// booked: JkrSpringsModel::work_lost) do work at the rate its own energy falls:
// for grains moving apart obliquely with spins, P_X = -dU_X/dt of that
// spring alone, by central differences in time (step 1e-3 of a
// displacement's scale: truncation ~1e-6, round-off ~1e-9), and the three
// add up to loads() to round-off.
TEST(DominikTielens, EachSpringsLoadsDoTheWorkOfItsOwnEnergy) {
  const dominik_tielens::State s = loaded_state();
  const double rj = 1.7 * kR, red = kR * rj / (kR + rj);
  const double distance = kR + rj - kJkr.equilibrium_overlap();
  const Vec3 v{0.3, -0.2, 0.1}, wi{2e5, -1e5, 3e5}, wj{-1e5, 4e5, 2e5};  // v_i - v_j [m/s], spins [rad/s]
  const auto at = [&](double t) {
    const Vec3 sep = distance * kNormal + t * v;
    const Vec3 n = sep / norm(sep);
    dominik_tielens::State st = s;
    st.pointer_i = rotated(s.pointer_i, t * wi);
    st.pointer_j = rotated(s.pointer_j, t * wj);
    st.twist = s.twist + t * dot(wi - wj, kNormal);  // n turns by O(t): the twist's rate at t = 0
    return dominik_tielens::energies(st, kSprings, n, kR, rj, red);
  };
  const dominik_tielens::SpringLoads l = dominik_tielens::loads_by_spring(s, kSprings, kNormal, distance, kR, rj, red);
  const double h = 1e-3 * kSprings.sliding_critical / norm(v);
  const dominik_tielens::SpringEnergies plus = at(h), minus = at(-h);
  const double rate[3] = {(plus.sliding - minus.sliding) / (2 * h), (plus.rolling - minus.rolling) / (2 * h),
                          (plus.twisting - minus.twisting) / (2 * h)};
  const dominik_tielens::Loads* each[3] = {&l.sliding, &l.rolling, &l.twisting};
  for (int k = 0; k < 3; ++k) {
    ASSERT_GT(std::abs(rate[k]), 0.0) << k;
    EXPECT_NEAR(each[k]->power(v, wi, wj), -rate[k], 1e-6 * std::abs(rate[k])) << "spring " << k;
  }
  const dominik_tielens::Loads sum = dominik_tielens::loads(s, kSprings, kNormal, distance, kR, rj, red);
  EXPECT_LT(norm(sum.force_i - l.sliding.force_i), 1e-13 * norm(sum.force_i));
  EXPECT_LT(norm(sum.torque_i - (l.sliding.torque_i + l.rolling.torque_i + l.twisting.torque_i)),
            1e-13 * norm(sum.torque_i));
  EXPECT_LT(norm(sum.torque_j - (l.sliding.torque_j + l.rolling.torque_j + l.twisting.torque_j)),
            1e-13 * norm(sum.torque_j));
}

// tau_i + tau_j + (x_i - x_j) x F_i = 0: exact up to round-off (1e-12 of the
// largest term).
TEST(DominikTielens, LoadsConserveAngularMomentum) {
  const dominik_tielens::State s = loaded_state();
  for (const double d : {kDistance, 2.0 * kR, 2.0 * kR + kJkr.critical_separation}) {
    const auto l = dominik_tielens::loads(s, kSprings, kNormal, d, kR, 1.7 * kR, kR * 1.7 * kR / (2.7 * kR));
    const Vec3 total = l.torque_i + l.torque_j + cross(d * kNormal, l.force_i);
    EXPECT_LT(norm(total), 1e-12 * (norm(l.torque_i) + norm(l.torque_j))) << d;
  }
}

// Stretched to three times its critical displacement, each spring yields back
// to it, the others unchanged, and the energy removed is 1/2 k (9 - 1) crit^2. A move of the pointers by c / R is renormalised,
// which shortens it by a relative ~(c / R)^2: 2e-6 for sliding (c = 2 zeta_crit
// = 1.4 nm, pointer moves c / 2R), 1e-5 for rolling (c = 2 xi_crit = 1.6 nm,
// moves c / R), and the energy removed differs from the above by as much
// (2e-5); in a run a step's excess is far smaller.
TEST(DominikTielens, EachSpringYieldsAtItsCriticalDisplacement) {
  {
    dominik_tielens::State s = dominik_tielens::State::formed(kNormal);
    const Vec3 slide{3.0 * kSprings.sliding_critical, 0, 0};  // grain i's pointer moved by zeta/(2R), j's by -zeta/(2R)
    s.pointer_i = shifted(s.pointer_i, slide / (2.0 * kR));
    s.pointer_j = shifted(s.pointer_j, -slide / (2.0 * kR));
    const double zeta = norm(dominik_tielens::displacements(s, kNormal, kR, kR, kRed).sliding);
    ASSERT_NEAR(zeta / kSprings.sliding_critical, 3.0, 3e-5);  // the set-up's renormalisation
    const auto lost = dominik_tielens::yield(s, kSprings, kNormal, kR, kR, kRed);
    const auto d = dominik_tielens::displacements(s, kNormal, kR, kR, kRed);
    EXPECT_NEAR(norm(d.sliding) / kSprings.sliding_critical, 1.0, 1e-5);
    EXPECT_LT(norm(d.rolling), 1e-8 * kSprings.rolling_critical);
    EXPECT_NEAR(lost.sliding / (0.5 * kSprings.sliding_stiffness * (zeta * zeta - std::pow(kSprings.sliding_critical, 2))),
                1.0, 2e-5);
    EXPECT_EQ(lost.rolling, 0.0);
  }
  {
    dominik_tielens::State s = dominik_tielens::State::formed(kNormal);
    const Vec3 roll{0, 3.0 * kSprings.rolling_critical, 0};  // both pointers moved by xi/(2 R_red) = xi / R
    s.pointer_i = shifted(s.pointer_i, roll / kR);
    s.pointer_j = shifted(s.pointer_j, roll / kR);
    const double xi = norm(dominik_tielens::displacements(s, kNormal, kR, kR, kRed).rolling);
    ASSERT_NEAR(xi / kSprings.rolling_critical, 3.0, 3e-5);
    const auto lost = dominik_tielens::yield(s, kSprings, kNormal, kR, kR, kRed);
    const auto d = dominik_tielens::displacements(s, kNormal, kR, kR, kRed);
    EXPECT_NEAR(norm(d.rolling) / kSprings.rolling_critical, 1.0, 3e-5);
    EXPECT_LT(norm(d.sliding), 1e-8 * kSprings.sliding_critical);
    EXPECT_NEAR(lost.rolling / (0.5 * kSprings.rolling_stiffness * (xi * xi - std::pow(kSprings.rolling_critical, 2))),
                1.0, 2e-5);
    EXPECT_EQ(lost.sliding, 0.0);
  }
  for (const double sign : {1.0, -1.0}) {  // both senses of twist yield
    dominik_tielens::State s = dominik_tielens::State::formed(kNormal);
    s.twist = sign * 3.0 * kSprings.twisting_critical;
    const auto lost = dominik_tielens::yield(s, kSprings, kNormal, kR, kR, kRed);
    EXPECT_EQ(s.twist, sign * kSprings.twisting_critical);
    EXPECT_NEAR(lost.twisting / (4.0 * kSprings.twisting_stiffness * std::pow(kSprings.twisting_critical, 2)), 1.0, 1e-14);
  }
}

// Rolling measured: the two grains counter-rotate in place (w_i = -w_j
// perpendicular to n: rolling without sliding) through a relative rotation
// of xi_crit / R_red (the elastic ramp) plus a quarter turn, the history
// advanced and yielded every step. The rolling energy dissipated is E_roll,
// up to the steps: each step stretches xi by h = R_red x (relative rotation
// per step) past xi_crit and removes 1/2 k_r ((xi_crit + h)^2 - xi_crit^2),
// h / (2 xi_crit) = 3.7e-3 more than k_r xi_crit h at 10^5 steps; with that
// factor the match is to 1e-5. No sliding or twist builds up, and the torque
// holds at k_r R_red xi_crit.
TEST(DominikTielens, RollingAQuarterTurnDissipatesTheRollingEnergy) {
  dominik_tielens::State s = dominik_tielens::State::formed(kNormal);
  const double rate = 1e6;  // |w_i| = |w_j| [rad/s]: relative spin 2e6 rad/s
  const Vec3 spin{rate, 0, 0};
  const double total = kSprings.rolling_critical / kRed + 0.5 * pi;  // relative rotation [rad]
  const int steps = 100000;
  const double dt = total / (2.0 * rate) / steps;
  double lost = 0.0;
  for (int k = 0; k < steps; ++k) {
    dominik_tielens::advance(s, spin, -spin, kNormal, dt);
    const auto y = dominik_tielens::yield(s, kSprings, kNormal, kR, kR, kRed);
    ASSERT_EQ(y.sliding, 0.0);
    lost += y.rolling;
  }
  const auto d = dominik_tielens::displacements(s, kNormal, kR, kR, kRed);
  EXPECT_LT(norm(d.sliding), 1e-9 * kSprings.sliding_critical);
  EXPECT_EQ(d.twist, 0.0);
  EXPECT_NEAR(norm(d.rolling) / kSprings.rolling_critical, 1.0, 1e-9);
  const double h = kRed * 2.0 * rate * dt;
  EXPECT_GT(h / (2.0 * kSprings.rolling_critical), 1e-3);  // the factor matters at this step
  EXPECT_NEAR(lost / (rolling::rolling_energy(kSilica.surface_energy, kRed, kXiCrit) * (1.0 + h / (2.0 * kSprings.rolling_critical))), 1.0, 1e-5);
  const auto l = dominik_tielens::loads(s, kSprings, kNormal, kDistance, kR, kR, kRed);
  EXPECT_NEAR(norm(l.torque_i) / (kSprings.rolling_stiffness * kRed * kSprings.rolling_critical), 1.0, 1e-6);
}

// A twist at a fixed normal: phi grows with the relative spin about n and
// yields at phi_crit; the torque is -k_t phi n on i.
TEST(DominikTielens, TwistingFollowsTheRelativeSpinAboutTheNormal) {
  dominik_tielens::State s = dominik_tielens::State::formed(kNormal);
  const double dt = 1e-12;
  dominik_tielens::advance(s, {0, 0, 1e7}, {0, 0, -1e7}, kNormal, dt);
  EXPECT_NEAR(s.twist, 2e-5, 1e-18);
  const auto l = dominik_tielens::loads(s, kSprings, kNormal, kDistance, kR, kR, kRed);
  EXPECT_NEAR(l.torque_i.z, -kSprings.twisting_stiffness * 2e-5, 1e-12 * kSprings.twisting_stiffness);
  EXPECT_NEAR(l.torque_j.z, kSprings.twisting_stiffness * 2e-5, 1e-12 * kSprings.twisting_stiffness);
  EXPECT_EQ(norm(l.force_i), 0.0);
}

// Kinematics: grain i translated across the normal by u (pointers fixed, as
// for grains that slide without turning) gives zeta = u (R_i + R_j) / d to
// first order (the pointers, fixed in the grains, now point off the new
// normal; the force k_s (w . n / d) zeta then pulls i back), and no rolling;
// grains of R and 1.7 R.
TEST(DominikTielens, SlidingDisplacementFollowsATangentialShift) {
  const double rj = 1.7 * kR, red = kR * rj / (kR + rj);
  const double d = kR + rj - kJkr.equilibrium_overlap();
  const dominik_tielens::State s = dominik_tielens::State::formed(kNormal);
  const Vec3 u{2e-10, -1e-10, 0};
  const Vec3 shifted = d * kNormal + u;
  const Vec3 n = shifted / norm(shifted);
  const auto disp = dominik_tielens::displacements(s, n, kR, rj, red);
  const Vec3 expected = ((kR + rj) / d) * u;
  // The next order is |u| / d = 1.1e-4 relative.
  EXPECT_LT(norm(disp.sliding - expected), 3.0 * norm(u) / d * norm(expected));
  EXPECT_EQ(norm(disp.rolling), 0.0);
}

// For unequal grains a sliding yield leaves the rolling displacement as it
// was (the pointers move by -+excess / (R_i + R_j)), and a rolling yield the
// sliding one.
TEST(DominikTielens, YieldsOfUnequalGrainsKeepTheOtherSpring) {
  const double rj = 2.0 * kR, red = kR * rj / (kR + rj);
  dominik_tielens::State s = dominik_tielens::State::formed(kNormal);
  const Vec3 slide{3.0 * kSprings.sliding_critical, 0, 0};
  s.pointer_i = shifted(s.pointer_i, slide / (kR + rj));
  s.pointer_j = shifted(s.pointer_j, -slide / (kR + rj));
  const auto before = dominik_tielens::displacements(s, kNormal, kR, rj, red);
  ASSERT_GT(norm(before.sliding), 2.9 * kSprings.sliding_critical);
  dominik_tielens::yield(s, kSprings, kNormal, kR, rj, red);
  const auto after = dominik_tielens::displacements(s, kNormal, kR, rj, red);
  EXPECT_NEAR(norm(after.sliding) / kSprings.sliding_critical, 1.0, 1e-5);
  EXPECT_LT(norm(after.rolling - before.rolling), 1e-8 * kSprings.rolling_critical);
  dominik_tielens::State r = dominik_tielens::State::formed(kNormal);
  const Vec3 roll{0, 3.0 * kSprings.rolling_critical, 0};
  // Pointers moved by xi / R_i and xi / R_j: rolling xi, no sliding.
  r.pointer_i = shifted(r.pointer_i, roll / kR);
  r.pointer_j = shifted(r.pointer_j, roll / rj);
  const auto rb = dominik_tielens::displacements(r, kNormal, kR, rj, red);
  ASSERT_LT(norm(rb.sliding), kSprings.sliding_critical);  // no sliding yield first
  dominik_tielens::yield(r, kSprings, kNormal, kR, rj, red);
  const auto ra = dominik_tielens::displacements(r, kNormal, kR, rj, red);
  EXPECT_NEAR(norm(ra.rolling) / kSprings.rolling_critical, 1.0, 3e-5);
  EXPECT_LT(norm(ra.sliding - rb.sliding), 1e-4 * kSprings.sliding_critical);
}

}  // namespace
}  // namespace dustsim
