// Two-grain runs through the full engine: restitution, sticking, contact time,
// and the dimer break-up threshold (docs/model.md).
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>

#include "contact/derived_constants.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/material.hpp"
#include "experiments/two_grain.hpp"
#include "io/config.hpp"

namespace dustsim {
namespace {

// Independent reference: the 1D normal law m_eff x'' = -f_rep(x, x') for the overlap
// x, integrated by classical RK4 with a step 500x finer than the engine's, and the
// exit crossing interpolated. `clip`: the repulsion is clipped at zero (never
// attractive), model.clip_repulsion. Returns the restitution coefficient.
double reference_restitution(const Material& m, double v, bool clip) {
  const DerivedConstants d = derive(m);
  const double k = 4.0 / 3.0 * d.reduced_modulus * std::sqrt(d.reduced_radius);
  const double m_eff = d.grain_mass / 2;
  auto acc = [&](double x, double xd) {
    double f = k * std::sqrt(std::max(x, 0.0)) * (x + m.damping_time * xd);
    if (clip) f = std::max(f, 0.0);
    return -f / m_eff;
  };
  const double h = 1e-13;
  double x = 0, xd = v;
  while (true) {
    const double k1x = xd, k1v = acc(x, xd);
    const double k2x = xd + h / 2 * k1v, k2v = acc(x + h / 2 * k1x, xd + h / 2 * k1v);
    const double k3x = xd + h / 2 * k2v, k3v = acc(x + h / 2 * k2x, xd + h / 2 * k2v);
    const double k4x = xd + h * k3v, k4v = acc(x + h * k3x, xd + h * k3v);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    xd += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (x < 0) return -xd / v;
  }
}

ModelSettings no_adhesion(bool clip = ModelSettings{}.clip_repulsion) {
  ModelSettings s;
  s.adhesion = false;
  s.clip_repulsion = clip;
  return s;
}

TEST(PairCollision, DefaultLawHasTheFittedRestitutionAtOneMeterPerSecond) {
  // Ringl et al. (2012) fitted A to e = 0.69 at 1 m/s; the default law is the
  // clipped one, which gives it (measured 0.6905; RK4: 0.6909).
  ASSERT_TRUE(ModelSettings{}.clip_repulsion);
  const PairCollisionResult r = run_pair_collision(silica(), no_adhesion(), {1.0});
  ASSERT_TRUE(r.touched);
  ASSERT_FALSE(r.stuck);
  EXPECT_NEAR(r.restitution, 0.69, 0.005);
}

TEST(PairCollision, UnclippedLawGivesTheLowerRestitution) {
  const PairCollisionResult r = run_pair_collision(silica(), no_adhesion(false), {1.0});
  EXPECT_NEAR(r.restitution, 0.680, 0.002);  // measured 0.6798 (RK4: 0.6803)
}

// Both variants of the normal law against the independent integration.
class RestitutionOfEachVariant : public testing::TestWithParam<bool> {};

TEST_P(RestitutionOfEachVariant, MatchesIndependentIntegrationAndFallsWithSpeed) {
  const bool clip = GetParam();
  double previous = 1.0;
  for (double v : {0.1, 1.0, 10.0}) {
    const PairCollisionResult r = run_pair_collision(silica(), no_adhesion(clip), {v});
    const double ref = reference_restitution(silica(), v, clip);
    // Velocity Verlet at dt = 50 ps resolves the contact with 60-150 steps; its
    // error on e is below 0.2 % (measured 0.01-0.07 %).
    EXPECT_NEAR(r.restitution, ref, 2e-3 * ref) << "v = " << v;
    EXPECT_LT(r.restitution, previous) << "v = " << v;
    previous = r.restitution;
  }
  // docs/model.md: unclipped 0.7825 at 0.1 m/s, 0.5461 at 10 m/s; clipped 0.7866, 0.5708.
  EXPECT_NEAR(reference_restitution(silica(), 0.1, clip), clip ? 0.787 : 0.783, 0.002);
  EXPECT_NEAR(reference_restitution(silica(), 10.0, clip), clip ? 0.571 : 0.546, 0.002);
}

INSTANTIATE_TEST_SUITE_P(Law, RestitutionOfEachVariant, testing::Values(true, false),
                         [](const testing::TestParamInfo<bool>& param_info) {
                           return param_info.param ? std::string("Clipped") : std::string("Unclipped");
                         });

TEST(PairCollision, ElasticHertzContactIsLosslessWithClosedFormDuration) {
  ModelSettings s = no_adhesion();
  s.damping = false;
  const Material m = silica();
  const PairCollisionResult r = run_pair_collision(m, s, {1.0});
  EXPECT_NEAR(r.restitution, 1.0, 1e-4);  // Verlet: energy error O(dt^2), ~1e-5 here
  // t_c = 2.9432 delta_max / v, delta_max = (5 m_eff v^2 / (4 k))^(2/5): within 0.5 %
  // (the crossings are interpolated linearly within a step of ~1 % of t_c).
  EXPECT_NEAR(r.contact_time, hertz_contact_time(m, 1.0), 5e-3 * r.contact_time);
  const DerivedConstants d = derive(m);
  const double k = 4.0 / 3.0 * d.reduced_modulus * std::sqrt(d.reduced_radius);
  const double delta_max = std::pow(5.0 * (d.grain_mass / 2) / (4.0 * k), 0.4);
  EXPECT_NEAR(r.max_overlap, delta_max, 2e-3 * delta_max);
}

TEST(PairCollision, AdhesionMakesSlowPairsStickAndLowersRestitution) {
  const PairCollisionResult slow = run_pair_collision(silica(), ModelSettings{}, {0.05});
  EXPECT_TRUE(slow.stuck);
  EXPECT_EQ(slow.restitution, 0.0);
  const PairCollisionResult fast = run_pair_collision(silica(), ModelSettings{}, {1.0});
  EXPECT_FALSE(fast.stuck);
  EXPECT_LT(fast.restitution, run_pair_collision(silica(), no_adhesion(), {1.0}).restitution);
}

TEST(PairCollision, OffCentreCollisionSpinsTheGrainsAndConservesEnergyBudget) {
  const double r = silica().grain_radius;
  const PairCollisionResult res = run_pair_collision(silica(), no_adhesion(), {2.0, 0.8 * r});
  ASSERT_TRUE(res.touched);
  EXPECT_NEAR(res.normal_speed_in, 2.0 * std::sqrt(1.0 - 0.16), 1e-3);  // v cos(theta), sin(theta) = b / 2R
  EXPECT_GT(res.spin_out, 0.0);  // sliding friction made them spin
  EXPECT_LT(res.kinetic_energy_out, res.kinetic_energy_in);
}

TEST(FragmentationVelocity, UndampedMatchesWorkOfAdhesion) {
  // Without damping, splitting the dimer costs the work against adhesion minus the
  // stored elastic energy: W = f_adh delta_equ - 2/5 f_adh delta_equ = 3/5 f_adh delta_equ,
  // and (m/4) v_frag^2 = W. The bisection resolves v to 1e-4; Verlet's energy error
  // over the short separation is far smaller.
  const Material m = silica();
  ModelSettings s;
  s.damping = false;
  const DerivedConstants d = derive(m);
  const double expected = std::sqrt(4.0 * 0.6 * d.adhesion_force * d.equilibrium_overlap / d.grain_mass);
  const FragmentationVelocity v = find_fragmentation_velocity(m, s, 1e-4);
  EXPECT_NEAR(v.relative, expected, 3e-3 * expected);
}

TEST(FragmentationVelocity, ThresholdIsBracketedByRunsThatDoAndDoNotSplit) {
  const Material m = silica();
  const ModelSettings s;
  const FragmentationVelocity v = find_fragmentation_velocity(m, s, 1e-4);
  EXPECT_FALSE(dimer_splits(m, s, 0.99 * v.relative));
  EXPECT_TRUE(dimer_splits(m, s, 1.01 * v.relative));
  EXPECT_FALSE(dimer_splits(m, s, v.low));
  EXPECT_TRUE(dimer_splits(m, s, v.high));
  EXPECT_NEAR(v.break_energy, derive(m).grain_mass / 4 * v.relative * v.relative, 1e-30);
  // Damping dissipates energy while the contact opens, so the threshold lies above
  // the undamped one.
  ModelSettings undamped;
  undamped.damping = false;
  EXPECT_GT(v.relative, find_fragmentation_velocity(m, undamped, 1e-3).high);
}

// The ice preset (docs/model.md, "Materials") at its own time step.
ModelSettings ice_law(bool adhesion) {
  ModelSettings s;
  s.time_step = preset_time_step("ice");
  s.adhesion = adhesion;
  return s;
}

TEST(IcePair, RestitutionIsSilicasAtEverySpeed) {
  // A_ice / t_c,ice = A_silica / t_c,silica, so e(v) is silica's at every v; the
  // law itself: the RK4 integration (h = 0.1 ps, 1/50 of ice's step) to 0.2 %.
  for (double v : {0.1, 1.0, 10.0}) {
    const PairCollisionResult r = run_pair_collision(ice(), ice_law(false), {v});
    ASSERT_TRUE(r.touched && !r.stuck) << "v = " << v;
    const double silica_e = run_pair_collision(silica(), no_adhesion(), {v}).restitution;
    EXPECT_NEAR(r.restitution, silica_e, 1e-3) << "v = " << v;  // measured: within 3e-4
    const double ref = reference_restitution(ice(), v, true);
    EXPECT_NEAR(r.restitution, ref, 2e-3 * ref) << "v = " << v;
  }
  // Ringl et al.'s fit for silica, kept for ice: e = 0.69 at 1 m/s (measured 0.6908).
  EXPECT_NEAR(run_pair_collision(ice(), ice_law(false), {1.0}).restitution, 0.69, 0.002);
}

TEST(IcePair, PresetTimeStepResolvesTheContact) {
  // The time step rule holds up to 100 m/s; an elastic 1 m/s contact takes ~210
  // steps and matches the closed-form Hertz duration to 0.5 %, without loss.
  const ModelSettings law = ice_law(false);
  for (double v : {1.0, 10.0, 100.0}) EXPECT_NO_THROW(check_time_step(ice(), law, v)) << "v = " << v;
  ModelSettings elastic = law;
  elastic.damping = false;
  const PairCollisionResult r = run_pair_collision(ice(), elastic, {1.0});
  EXPECT_NEAR(r.restitution, 1.0, 1e-4);
  EXPECT_NEAR(r.contact_time, hertz_contact_time(ice(), 1.0), 5e-3 * r.contact_time);
  EXPECT_GT(r.contact_time / law.time_step, 200.0);
  // Silica's time step would not resolve an ice collision at the default 5 m/s.
  ModelSettings coarse = law;
  coarse.time_step = ModelSettings{}.time_step;
  EXPECT_THROW(check_time_step(ice(), coarse, 5.0), InputError);
}

TEST(IcePair, AdhesionHoldsPairsThatSilicaWouldLetBounce) {
  // f_adh delta_equ per unit mass is 711 times silica's: at 1 m/s ice grains
  // stick, silica grains bounce (e = 0.558).
  EXPECT_TRUE(run_pair_collision(ice(), ice_law(true), {1.0}).stuck);
  EXPECT_FALSE(run_pair_collision(silica(), ModelSettings{}, {1.0}).stuck);
}

TEST(IceFragmentationVelocity, UndampedMatchesWorkOfAdhesionAndDampingRaisesIt) {
  // (m/4) v^2 = 3/5 f_adh delta_equ without damping: 7.278 m/s for ice.
  const Material m = ice();
  ModelSettings undamped = ice_law(true);
  undamped.damping = false;
  const DerivedConstants d = derive(m);
  const double expected = std::sqrt(4.0 * 0.6 * d.adhesion_force * d.equilibrium_overlap / d.grain_mass);
  EXPECT_NEAR(expected, 7.278, 1e-3);
  EXPECT_NEAR(find_fragmentation_velocity(m, undamped, 1e-3).relative, expected, 3e-3 * expected);
  // With damping (docs/model.md: 9.0895 m/s at 5 ps, 25 % above the undamped one).
  const FragmentationVelocity v = find_fragmentation_velocity(m, ice_law(true), 1e-3);
  EXPECT_NEAR(v.relative, 9.09, 0.02);
}

// The two-grain experiments stop on a signal, and refuse up front a time step
// that would take more than 1e9 steps unless allowed.
TEST(TwoGrain, ExperimentsStopOnASignalAndRefuseAbsurdStepCounts) {
  raise_interrupt(SIGINT);
  EXPECT_THROW(run_pair_collision(silica(), ModelSettings{}, {1.0}), Interrupted);
  EXPECT_THROW(find_fragmentation_velocity(silica(), ModelSettings{}, 1e-4), Interrupted);
  clear_interrupt();

  ModelSettings tiny_step;
  tiny_step.time_step = 1e-30;
  try {
    run_pair_collision(silica(), tiny_step, {1.0});
    ADD_FAILURE() << "dt = 1e-30 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("model.time_step = 1e-30: gives the pair collision up to"), std::string::npos)
        << e.what();
  }
  // 18 trials of 1e-6 s at 1e-15 s: 1.8e10 steps.
  tiny_step.time_step = 1e-15;
  try {
    find_fragmentation_velocity(silica(), tiny_step, 1e-4);
    ADD_FAILURE() << "a v_frag search of 1.8e10 steps accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gives the v_frag search up to 1.8e+10 steps"), std::string::npos) << e.what();
  }
  // Allowed, the refusal is lifted (the signal then stops it at its first step).
  PairCollisionSpec allowed{1.0};
  allowed.allow_long_run = true;
  tiny_step.time_step = 1e-30;
  raise_interrupt(SIGINT);
  EXPECT_THROW(run_pair_collision(silica(), tiny_step, allowed), Interrupted);
  clear_interrupt();
}

}  // namespace
}  // namespace dustsim
