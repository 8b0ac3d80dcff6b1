// The JKR normal force of the jkr-dt law (contact/jkr.hpp; docs/model.md,
// "The jkr-dt law") against its closed forms (Johnson, Kendall & Roberts 1971;
// Wada et al. 2007, section 2.1).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "contact/jkr.hpp"
#include "core/material.hpp"

namespace dustsim {
namespace {

using std::numbers::pi;

// Two like silica grains of the silica preset: R_red = R_g / 2, E* = Y / (2 (1 - nu^2)).
const Material kSilica = silica_printed();  // gamma = 0.05 J/m^2, the values quoted below
const double kReducedRadius = kSilica.grain_radius / 2.0;
const jkr::Scales kScales = jkr::Scales::of(kReducedRadius, kSilica.reduced_modulus(), kSilica.surface_energy);

TEST(Jkr, ScalesAreTheClosedForms) {
  const double gamma = kSilica.surface_energy, r = kReducedRadius, e = kSilica.reduced_modulus();
  const double a0 = std::cbrt(9.0 * pi * gamma * r * r / e);
  EXPECT_NEAR(kScales.equilibrium_radius / a0, 1.0, 1e-15);
  EXPECT_NEAR(kScales.pull_off_force / (3.0 * pi * gamma * r), 1.0, 1e-15);
  EXPECT_NEAR(kScales.critical_separation / (a0 * a0 / (2.0 * std::cbrt(6.0) * r)), 1.0, 1e-15);
  // Silica (R_g = 0.76 um, gamma = 0.05 J/m^2, E* = 27.8 GPa): a0 = 19.4 nm, F_c = 179 nN.
  EXPECT_NEAR(kScales.equilibrium_radius, 1.9436e-8, 1e-12);
  EXPECT_NEAR(kScales.pull_off_force, 1.7907e-7, 1e-11);
}

// a(delta) inverts delta(a) from the break to twenty equilibrium overlaps;
// the residual is in units of delta_c (a few ulps: 2.4e-14 measured).
TEST(Jkr, ContactRadiusInvertsTheOverlapOnTheStableBranch) {
  const double dc = kScales.critical_separation;
  double worst = 0.0, previous = 0.0;
  for (int k = 0; k <= 20000; ++k) {
    const double overlap = -dc + k * (20.0 * kScales.equilibrium_overlap() + dc) / 20000.0;
    const double a = jkr::contact_radius(overlap, kScales);
    ASSERT_TRUE(std::isfinite(a)) << overlap;
    if (k > 0) {
      EXPECT_GT(a, previous) << "not the stable branch at delta = " << overlap;
    }
    previous = a;
    worst = std::max(worst, std::abs(jkr::overlap(a, kScales) - overlap) / dc);
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(Jkr, EquilibriumFormingAndBreakingPoints) {
  const double a0 = kScales.equilibrium_radius, fc = kScales.pull_off_force;
  // F = 0 at delta_eq = a0^2 / (3 R_red), where a = a0.
  EXPECT_NEAR(jkr::contact_radius(kScales.equilibrium_overlap(), kScales) / a0, 1.0, 1e-13);
  EXPECT_NEAR(kScales.equilibrium_overlap(), a0 * a0 / (3.0 * kReducedRadius), 1e-25);
  EXPECT_NEAR(jkr::force(a0, kScales) / fc, 0.0, 1e-14);
  // At touching: a = (2/3)^(2/3) a0 and F = -8/9 F_c.
  const double a_touch = jkr::contact_radius(0.0, kScales);
  EXPECT_NEAR(a_touch / a0, std::pow(2.0 / 3.0, 2.0 / 3.0), 1e-13);
  EXPECT_NEAR(jkr::forming_radius(kScales) / a_touch, 1.0, 1e-13);
  EXPECT_NEAR(jkr::force(a_touch, kScales) / fc, -8.0 / 9.0, 1e-12);
  // At the break, delta = -delta_c: a = 6^(-2/3) a0 and F = -5/9 F_c. The
  // closed form meets a double root there: a to 1e-7 (sqrt of the rounding).
  const double a_break = jkr::contact_radius(-kScales.critical_separation, kScales);
  EXPECT_NEAR(a_break / a0, std::pow(6.0, -2.0 / 3.0), 1e-7);
  EXPECT_NEAR(jkr::breaking_radius(kScales) / a0, std::pow(6.0, -2.0 / 3.0), 1e-15);
  EXPECT_NEAR(jkr::force(a_break, kScales) / fc, -5.0 / 9.0, 1e-6);
  EXPECT_TRUE(jkr::holds(-kScales.critical_separation, kScales));
  EXPECT_FALSE(jkr::holds(-kScales.critical_separation * (1.0 + 1e-12), kScales));
}

// The pull-off force: the most attractive force on the curve F(a) is -F_c,
// at a = (1/2)^(2/3) a0 (a load-controlled pull separates there).
TEST(Jkr, TheMostAttractiveForceIsThePullOffForce) {
  const double a0 = kScales.equilibrium_radius;
  double least = 0.0, at = 0.0;
  for (int k = 1; k <= 200000; ++k) {
    const double a = a0 * k / 200000.0;
    const double f = jkr::force(a, kScales);
    if (f < least) least = f, at = a;
  }
  EXPECT_NEAR(least / kScales.pull_off_force, -1.0, 1e-9);
  EXPECT_NEAR(at / a0, std::pow(0.5, 2.0 / 3.0), 1e-5);  // the grid's spacing
}

// U is the integral of F d(delta): checked by the trapezoid rule along
// delta from the break to 3 delta_eq (error ~ h^2 F'': < 1e-8 of F_c delta_c
// at 10^5 steps), and zero at x = 0 (the separated grains).
TEST(Jkr, EnergyIsTheWorkOfTheForce) {
  const double dc = kScales.critical_separation, fc = kScales.pull_off_force;
  const double lo = -dc * (1.0 - 1e-9), hi = 3.0 * kScales.equilibrium_overlap();
  const int steps = 100000;
  double work = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double d0 = lo + (hi - lo) * k / steps, d1 = lo + (hi - lo) * (k + 1) / steps;
    work += 0.5 * (jkr::force(jkr::contact_radius(d0, kScales), kScales) +
                   jkr::force(jkr::contact_radius(d1, kScales), kScales)) * (d1 - d0);
  }
  const double du = jkr::energy(jkr::contact_radius(hi, kScales), kScales) -
                    jkr::energy(jkr::contact_radius(lo, kScales), kScales);
  EXPECT_NEAR(work / (fc * dc), du / (fc * dc), 1e-6);
  EXPECT_EQ(jkr::energy(0.0, kScales), 0.0);
}

// The work to pull a contact from equilibrium to its break,
// E_break = U(break) - U(equilibrium) = 1.5426 F_c delta_c (Wada et al. 2007:
// "about 1.54 F_c delta_c"); the energy left in the contact at the break
// (lost when it snaps off) and the energy released when it forms at touching
// follow from the same U: 0.0889 and 0.8466 F_c delta_c.
TEST(Jkr, BreakingEnergyIsWadasOnePointFiveFour) {
  const double unit = kScales.pull_off_force * kScales.critical_separation;
  const double u_eq = jkr::energy(kScales.equilibrium_radius, kScales);
  const double u_break = jkr::energy(jkr::breaking_radius(kScales), kScales);
  const double u_form = jkr::energy(jkr::forming_radius(kScales), kScales);
  EXPECT_NEAR((u_break - u_eq) / unit, 1.5426, 1e-4);
  EXPECT_NEAR(u_break / unit, 0.0889, 1e-4);
  EXPECT_NEAR(u_form / unit, -0.8466, 1e-4);
}

// The scales follow the pair's radius: a0 ~ R_red^(2/3), F_c ~ R_red,
// delta_c ~ R_red^(1/3) (two-radius pairs take the pair's R_red).
TEST(Jkr, ScalesFollowTheReducedRadius) {
  const jkr::Scales big = jkr::Scales::of(8.0 * kReducedRadius, kSilica.reduced_modulus(), kSilica.surface_energy);
  EXPECT_NEAR(big.equilibrium_radius / kScales.equilibrium_radius, 4.0, 1e-13);
  EXPECT_NEAR(big.pull_off_force / kScales.pull_off_force, 8.0, 1e-13);
  EXPECT_NEAR(big.critical_separation / kScales.critical_separation, 2.0, 1e-13);
}

}  // namespace
}  // namespace dustsim
