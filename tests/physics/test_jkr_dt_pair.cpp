// The jkr-dt law in the engine (its pair state in engine/pair_history.hpp; docs/model.md,
// "The jkr-dt law"): two-grain runs against the law's closed forms, the
// energy balance with every mechanism's loss, and contact history that
// survives neighbour-list rebuilds and grain re-sorting, at one and two
// threads.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/derived_constants.hpp"
#include "contact/jkr_dt_model.hpp"
#include "core/error.hpp"
#include "engine/simulation.hpp"
#include "engine/spatial_order.hpp"
#include "experiments/two_grain.hpp"
#include "generate/collision_setup.hpp"

namespace dustsim {
namespace {

// A box of 26 R_g: the neighbour search's cells (2 R_g + skin) number a few
// thousand, so the frequent rebuilds below stay cheap.
constexpr double kBox = 2e-5;
const Vec3 kCentre{kBox / 2, kBox / 2, kBox / 2};

ModelSettings jkr_settings(bool damping = true, bool friction = true) {
  ModelSettings s;
  s.contact = kJkrSpringsLaw;
  s.damping = damping;
  s.friction = friction;
  return s;
}

// Two silica grains (gamma = 0.05 J/m^2) on the x axis, centres `distance` apart, with velocities
// and spins given; skin 0.1 R_g.
Simulation pair_run(double distance, const Vec3& v0, const Vec3& v1, const ModelSettings& s, int threads = 1,
                    const Vec3& w0 = {}, const Vec3& w1 = {}, double skin_fraction = 0.1) {
  const Material m = silica_printed();
  Particles p;
  p.add(kCentre - Vec3{distance / 2, 0, 0}, v0, m.grain_radius, m.density, 0, w0);
  p.add(kCentre + Vec3{distance / 2, 0, 0}, v1, m.grain_radius, m.density, 1, w1);
  SimulationSettings ss;
  ss.skin = skin_fraction * m.grain_radius;
  ss.threads = threads;
  ss.sort_grains = false;
  ss.energy_by_mechanism = true;  // the tests read the losses by mechanism
  return Simulation(std::move(p), Box{kBox}, JkrSpringsModel(m, s), ss);
}

double overlap_of(const Simulation& sim) {
  const Particles& p = sim.particles();
  return p.radius[0] + p.radius[1] - norm(sim.box().minimum_image(p.position[0] - p.position[1]));
}

const Material kSilica = silica_printed();  // gamma = 0.05 J/m^2, the values quoted below
const jkr::Scales kScales = like_grain_scales(kSilica);
const double kR = kSilica.grain_radius;
const double kMass = derive(kSilica).grain_mass;

// A slow head-on approach with damping: the pair sticks and comes to rest
// where the JKR force vanishes, delta_0 = a0^2 / (3 R_red) (a = a0): the
// measured overlap to 1e-6 of it after 4 us (the damped oscillation's
// amplitude has fallen by far more than that).
TEST(JkrSpringsPair, ComesToRestAtTheJkrEquilibrium) {
  Simulation sim = pair_run(2.0 * kR + 1e-9, {0.025, 0, 0}, {-0.025, 0, 0}, jkr_settings());
  sim.run(80000);
  ASSERT_EQ(sim.contact_count(), 1u);
  EXPECT_NEAR(overlap_of(sim) / kScales.equilibrium_overlap(), 1.0, 1e-6);
  EXPECT_NEAR(jkr::contact_radius(overlap_of(sim), kScales) / kScales.equilibrium_radius, 1.0, 1e-6);
}

// A resting dimer pulled apart (damping off, both grains given +-v/2 along
// the axis, v 2 % above the breaking speed): the most attractive force on the
// way is the pull-off force -F_c (at a = 4^(-1/3) a0, before the break at
// -delta_c, where the force is -5/9 F_c); measured from the grains' forces
// each step, to 1e-4 (the force is flat at its minimum).
TEST(JkrSpringsPair, PullingApartPassesThePullOffForceAndBreaksAtTheCriticalSeparation) {
  const double breaking = jkr::energy(jkr::breaking_radius(kScales), kScales) - jkr::energy(kScales.equilibrium_radius, kScales);
  const double v_break = std::sqrt(4.0 * breaking / kMass);
  const double v = 1.02 * v_break;
  Simulation sim = pair_run(2.0 * kR - kScales.equilibrium_overlap(), {-v / 2, 0, 0}, {v / 2, 0, 0},
                            jkr_settings(false));
  double least = 0.0, last_overlap_in_contact = 0.0;
  while (sim.contact_count() > 0 && sim.time() < 1e-6) {
    sim.step();
    // The force on grain 1 (at +x) along +x: the JKR force, attractive negative.
    if (sim.contact_count() > 0) {
      least = std::min(least, sim.particles().force[1].x);
      last_overlap_in_contact = overlap_of(sim);
    }
  }
  ASSERT_EQ(sim.contact_count(), 0u) << "the dimer did not break";
  EXPECT_NEAR(least / kScales.pull_off_force, -1.0, 1e-4);
  // The last overlap in contact lies within one step's travel of -delta_c.
  EXPECT_GE(last_overlap_in_contact, -kScales.critical_separation);
  EXPECT_LT(last_overlap_in_contact, -kScales.critical_separation + 1.5 * v * sim.time_step());
}

// The dimer break-up speed (dustsim vfrag's bisection, damping off) is the
// closed form (m/4) v^2 = U(break) - U(equilibrium) = 1.5426 F_c delta_c, to
// 1e-3 (the bisection's 1e-4 and one step's overshoot).
TEST(JkrSpringsPair, BreakUpSpeedIsTheBreakingEnergy) {
  const double breaking = jkr::energy(jkr::breaking_radius(kScales), kScales) - jkr::energy(kScales.equilibrium_radius, kScales);
  EXPECT_NEAR(breaking / (kScales.pull_off_force * kScales.critical_separation), 1.5426, 1e-4);
  const FragmentationVelocity v = find_fragmentation_velocity(kSilica, jkr_settings(false), 1e-4);
  EXPECT_NEAR(v.relative / std::sqrt(4.0 * breaking / kMass), 1.0, 1e-3);
}

// Two grains meeting head-on without damping stick below the speed whose
// kinetic energy is what a contact loses from forming at touching to breaking
// at -delta_c, 0.9355 F_c delta_c (jkr_sticking_speed): 3 % below sticks, 3 %
// above bounces. A contact forms at the first step in contact, up to v dt past
// touching, where U is lower by up to F_c v dt: the booked hysteresis exceeds
// 0.9355 F_c delta_c by at most that (4.5 % in energy, 2.2 % in speed, at
// 0.23 m/s and 50 ps).
TEST(JkrSpringsPair, UndampedPairsStickBelowTheHysteresisSpeed) {
  const double v_stick = jkr_sticking_speed(kSilica);
  EXPECT_NEAR(0.25 * kMass * v_stick * v_stick / (kScales.pull_off_force * kScales.critical_separation), 0.9355, 1e-4);
  PairCollisionSpec spec;
  spec.max_time = 2e-7;
  spec.speed = 0.97 * v_stick;
  EXPECT_TRUE(run_pair_collision(kSilica, jkr_settings(false), spec).stuck);
  spec.speed = 1.03 * v_stick;
  const PairCollisionResult out = run_pair_collision(kSilica, jkr_settings(false), spec);
  EXPECT_FALSE(out.stuck);
  // What it lost is the hysteresis alone.
  ASSERT_TRUE(out.dissipated.has_value());
  EXPECT_EQ(out.dissipated->damping, 0.0);
  const double hysteresis = 0.9355 * kScales.pull_off_force * kScales.critical_separation;
  const double step_error = kScales.pull_off_force * spec.speed * jkr_settings().time_step;
  EXPECT_GE(out.dissipated->forming + out.dissipated->breaking, hysteresis * (1 - 1e-4));
  EXPECT_LE(out.dissipated->forming + out.dissipated->breaking, hysteresis + step_error);
}

// The energy balance of an off-centre collision with spins, damping and
// springs on (dt = 5 ps): the kinetic energy in equals what is left (kinetic
// and contact energy) plus every mechanism's loss, to 1.5e-3 of it (measured
// 6.8e-4: the force's jump when a contact forms makes a step's error of about
// F_c v dt, 4e-4 of it, and the damping's work is booked to first order in dt).
TEST(JkrSpringsPair, EnergyBalanceBooksEveryMechanism) {
  ModelSettings s = jkr_settings();
  s.time_step = 5e-12;
  const Material m = kSilica;
  Particles p;
  p.add(kCentre - Vec3{kR * 1.001, 0.4 * kR, 0}, {0.6, 0, 0.05}, kR, m.density, 0, {0, 2e5, 1e5});
  p.add(kCentre + Vec3{kR * 1.001, 0.4 * kR, 0}, {-0.6, 0, 0}, kR, m.density, 1, {3e5, 0, 0});
  SimulationSettings ss;
  ss.skin = 0.1 * kR;
  ss.energy_by_mechanism = true;
  Simulation sim(std::move(p), Box{kBox}, JkrSpringsModel(m, s), ss);
  const double e0 = sim.energies().total();
  sim.run(200000);  // 1 us
  const Energies e = sim.energies();
  const Dissipation& lost = sim.dissipated();
  EXPECT_GT(lost.damping, 0.0);
  EXPECT_GT(lost.forming, 0.0);
  EXPECT_GT(lost.sliding + lost.rolling + lost.twisting, 0.0) << "no spring yielded";
  EXPECT_NEAR((e.total() + lost.total()) / e0, 1.0, 1.5e-3);  // measured 6.8e-4
}

// Rebuilds of the neighbour list carry the contact's history: a dimer that
// drifts across the box (a rebuild every few steps with a 1 nm skin, just
// above delta_c) while stretched to near -delta_c and back keeps its contact
// at every step, and runs bit for bit as with a skin of 2 R_g that never
// rebuilds (two grains: the list holds one pair either way).
TEST(JkrSpringsPair, HistorySurvivesNeighbourListRebuilds) {
  const double breaking = jkr::energy(jkr::breaking_radius(kScales), kScales) - jkr::energy(kScales.equilibrium_radius, kScales);
  const double v = 0.98 * std::sqrt(4.0 * breaking / kMass);
  const Vec3 drift{0.0, 1.0, 0.5};
  const Vec3 w0{1e5, 2e5, 0}, w1{0, -1e5, 3e5};
  for (const int threads : {1, 2}) {
    Simulation often = pair_run(2.0 * kR - kScales.equilibrium_overlap(), drift - Vec3{v / 2, 0, 0},
                                drift + Vec3{v / 2, 0, 0}, jkr_settings(false), threads, w0, w1, 1e-9 / kR);
    Simulation never = pair_run(2.0 * kR - kScales.equilibrium_overlap(), drift - Vec3{v / 2, 0, 0},
                                drift + Vec3{v / 2, 0, 0}, jkr_settings(false), threads, w0, w1, 2.0);
    double deepest = 0.0;
    // Fewer steps at two threads: a parallel region per step costs much on a
    // loaded machine, and the stretch to near -delta_c comes within 100.
    for (int k = 0; k < (threads == 1 ? 600 : 250); ++k) {
      often.step();
      never.step();
      ASSERT_EQ(often.contact_count(), 1u) << "step " << k << ", " << threads << " threads";
      deepest = std::min(deepest, overlap_of(often));
    }
    EXPECT_GT(often.neighbors().builds(), 10u);  // about one every 20 steps
    EXPECT_EQ(never.neighbors().builds(), 1u);
    EXPECT_LT(deepest, -0.9 * kScales.critical_separation);  // it came near the break
    EXPECT_EQ(often.particles().position, never.particles().position);
    EXPECT_EQ(often.particles().spin, never.particles().spin);
    const JkrSpringsContact* a = often.pair_state<JkrSpringsContact>(0, 1);
    const JkrSpringsContact* b = never.pair_state<JkrSpringsContact>(0, 1);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->springs.pointer_i, b->springs.pointer_i);
    EXPECT_EQ(a->springs.twist, b->springs.twist);
    EXPECT_NE(a->springs.twist, 0.0);
  }
}

// A block of 13 x 13 x 13 grains at the JKR bond distance with random
// velocities and spins (2197 grains: two parts of the force schedule, one per
// thread, with face pairs between them): contacts form, stretch, yield and break; re-sorted at
// every rebuild, the run gives the same bits at one and two threads, and its
// formed contacts are those of the ids (re-sorting changes the indices, not
// the contacts). Booking the losses by mechanism leaves the motion as it is,
// bit for bit (the law's state included: the contacts and their count).
TEST(JkrSpringsPair, ManyGrainsGiveTheSameBitsAtOneAndTwoThreads) {
  const auto run = [&](int threads, bool book = true) {
    Particles p;
    std::uint64_t state = 12345;
    const auto uniform = [&] {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      return static_cast<double>(state >> 11) * 0x1.0p-53 * 2.0 - 1.0;
    };
    const double spacing = 2.0 * kR - kScales.equilibrium_overlap();
    for (int x = 0; x < 13; ++x)
      for (int y = 0; y < 13; ++y)
        for (int z = 0; z < 13; ++z)
          p.add(kCentre + spacing * Vec3{x - 6.0, y - 6.0, z - 6.0}, 0.3 * Vec3{uniform(), uniform(), uniform()}, kR,
                kSilica.density, 0, 3e5 * Vec3{uniform(), uniform(), uniform()});
    SimulationSettings ss;
    ss.skin = 0.002 * kR;  // 1.5 nm > delta_c: a rebuild about every 50 steps
    ss.threads = threads;
    ss.energy_by_mechanism = book;
    Simulation sim(std::move(p), Box{kBox}, JkrSpringsModel(kSilica, jkr_settings()), ss);
    EXPECT_GE(sim.contact_count(), 6000u);  // 3 x 13 x 13 x 12 = 6084 bonds
    sim.run(400);
    return sim;
  };
  const Simulation one = run(1), two = run(2);
  EXPECT_GT(one.neighbors().builds(), 2u);
  EXPECT_EQ(one.particles().id, two.particles().id);
  EXPECT_EQ(one.particles().position, two.particles().position);
  EXPECT_EQ(one.particles().spin, two.particles().spin);
  EXPECT_EQ(one.contact_count(), two.contact_count());
  EXPECT_GT(one.contact_count(), 4000u);
  const Dissipation& a = one.dissipated();
  const Dissipation& b = two.dissipated();
  EXPECT_EQ(a.damping, b.damping);
  EXPECT_EQ(a.sliding, b.sliding);
  EXPECT_EQ(a.rolling, b.rolling);
  EXPECT_EQ(a.twisting, b.twisting);
  EXPECT_EQ(a.forming, b.forming);
  EXPECT_EQ(a.breaking, b.breaking);
  EXPECT_EQ(a.total(), b.total());
  EXPECT_GT(a.rolling + a.sliding, 0.0);
  for (const int threads : {1, 2}) {
    const Simulation plain = run(threads, false);
    EXPECT_FALSE(plain.books_losses());
    EXPECT_EQ(plain.dissipated().total(), 0.0);
    EXPECT_EQ(plain.particles().id, one.particles().id) << threads;
    EXPECT_EQ(plain.particles().position, one.particles().position) << threads;
    EXPECT_EQ(plain.particles().velocity, one.particles().velocity) << threads;
    EXPECT_EQ(plain.particles().spin, one.particles().spin) << threads;
    EXPECT_EQ(plain.contact_count(), one.contact_count()) << threads;
  }
}

// A resting dimer whose grains spin against each other about the line of
// centres twists its contact; spinning against each other about an axis
// across it, the contact rolls (pointers n_i + n_j != 0, n_i - n_j stays
// along n, no force). Without damping each spring winds up, yields and stops
// the relative spin: the losses go to that mechanism alone (the others below
// 1e-9 of it: round-off) and match the drop of the total energy (kinetic
// plus JKR and spring energy) to 1e-4 (measured -1.4e-5 twisting, -6e-8
// rolling).
TEST(JkrSpringsPair, TwistingAndRollingEachBookTheirOwnLoss) {
  struct Case {
    const char* name;
    Vec3 spin;
    double Dissipation::*mechanism;
    std::uint64_t steps;
  };
  for (const Case& c : {Case{"twisting", {2e6, 0, 0}, &Dissipation::twisting, 20000},
                        Case{"rolling", {0, 2e5, 0}, &Dissipation::rolling, 60000}}) {
    Simulation sim = pair_run(2.0 * kR - kScales.equilibrium_overlap(), {}, {}, jkr_settings(false), 1, c.spin,
                              -1.0 * c.spin);
    const Energies e0 = sim.energies();
    sim.run(c.steps);
    const double drop = e0.total() - sim.energies().total();
    const Dissipation& lost = sim.dissipated();
    ASSERT_GT(drop, 0.5 * e0.rotational) << c.name;  // most of the spin's energy is gone
    EXPECT_NEAR(lost.total() / drop, 1.0, 1e-4) << c.name;
    const double own = lost.*c.mechanism;
    for (double Dissipation::*other : {&Dissipation::damping, &Dissipation::sliding, &Dissipation::rolling,
                                       &Dissipation::twisting, &Dissipation::forming, &Dissipation::breaking}) {
      if (other != c.mechanism) {
        EXPECT_LT(std::abs(lost.*other), 1e-9 * own) << c.name;
      }
    }
  }
}

// Two clusters of 150 grains bonded at the JKR delta_0 meet at 3 m/s for
// 1 us. The losses booked by mechanism (each damping and spring term's work
// at the full-step velocities, less the rise of the spring's energy; forming
// and breaking) against the drop of the total energy (kinetic plus contact):
// with damping within 0.2 % (measured +0.12 %; booking the damping's power
// and the springs' yields at the half-step velocities, as before 2026-12-22,
// gave +1.4 %). Without damping what is left is the JKR force's jump when a
// contact forms at touching or breaks at -delta_c, up to F v dt per event
// and unbooked: below 1 % at dt = 50 ps (measured 0.45 %; half-step booking
// 3.0 %), and it falls with dt (measured 0.19 % at 25 ps: first order).
struct ClusterBalance {
  double drop, booked;
};
ClusterBalance jkr_cluster_balance(bool damping, double dt) {
  ModelSettings law = jkr_settings(damping);
  law.time_step = dt;
  CollisionSpec spec;
  spec.grains = 150;
  spec.filling_factor = 0.17;
  spec.box = 2e-4;
  spec.speed = 3.0;
  CollisionSetup setup = set_up_collision(kSilica, spec, law);
  SimulationSettings ss;
  ss.skin = 0.05 * kR;
  ss.threads = 1;
  ss.energy_by_mechanism = true;
  Simulation sim(std::move(setup.particles), setup.box, JkrSpringsModel(kSilica, law), ss);
  const double e0 = sim.energies().total();
  sim.run(static_cast<std::uint64_t>(std::llround(1e-6 / dt)));
  return {e0 - sim.energies().total(), sim.dissipated().total()};
}

TEST(JkrSpringsCollision, BookedLossesAreTheEnergyDrop) {
  const ClusterBalance damped = jkr_cluster_balance(true, 5e-11);
  ASSERT_GT(damped.drop, 0.0);
  EXPECT_NEAR(damped.booked / damped.drop, 1.0, 2e-3);
  const ClusterBalance coarse = jkr_cluster_balance(false, 5e-11);
  const ClusterBalance fine = jkr_cluster_balance(false, 2.5e-11);
  ASSERT_GT(coarse.drop, 0.0);
  const double gap_coarse = coarse.booked / coarse.drop - 1.0, gap_fine = fine.booked / fine.drop - 1.0;
  EXPECT_GT(gap_coarse, 0.0);
  EXPECT_LT(gap_coarse, 1e-2);
  EXPECT_GT(gap_fine, 0.0);
  EXPECT_LT(gap_fine, 0.6 * gap_coarse);
}

// Re-sorting flips a pair's order in the list: the carried history swaps its
// pointers (the twist keeps its sign), so every grain, known by its id, feels
// the same force and torque before and after (to round-off: the pair's
// arithmetic runs with i and j exchanged).
TEST(JkrSpringsPair, AFlippedPairKeepsItsLoads) {
  SimulationSettings ss;
  ss.skin = 0.1 * kR;
  ss.sort_grains = false;
  Particles p;
  p.add(kCentre, {}, kR, kSilica.density, 0, {2e5, 0, 1e5});
  p.add(kCentre + Vec3{2.0 * kR - kScales.equilibrium_overlap(), 0, 0}, {}, kR, kSilica.density, 1, {0, -3e5, 2e5});
  Simulation sim(std::move(p), Box{kBox}, JkrSpringsModel(kSilica, jkr_settings(false)), ss);
  sim.run(200);  // the spins load every spring
  // The reference: the same state evaluated once more without the flip.
  Simulation ref = sim;
  ref.refresh();
  const JkrSpringsContact before = *ref.pair_state<JkrSpringsContact>(0, 1);
  ASSERT_NE(before.springs.twist, 0.0);
  const Vec3 f0 = ref.particles().force[0], t0 = ref.particles().torque[0], t1 = ref.particles().torque[1];
  permute(sim.particles(), {1, 0});  // grain id 1 is now index 0
  sim.refresh();
  const Particles& q = sim.particles();
  ASSERT_EQ(q.id[0], 1u);
  const JkrSpringsContact* after = sim.pair_state<JkrSpringsContact>(0, 1);
  ASSERT_NE(after, nullptr);
  EXPECT_EQ(after->springs.pointer_i, before.springs.pointer_j);
  EXPECT_EQ(after->springs.pointer_j, before.springs.pointer_i);
  EXPECT_EQ(after->springs.twist, before.springs.twist);
  EXPECT_LT(norm(q.force[1] - f0), 1e-12 * norm(f0));
  EXPECT_LT(norm(q.torque[1] - t0), 1e-12 * norm(t0));
  EXPECT_LT(norm(q.torque[0] - t1), 1e-12 * norm(t1));
  EXPECT_GT(norm(t0), 0.0);
}

TEST(JkrSpringsPair, BadSettingsAreInputErrors) {
  ModelSettings no_adhesion = jkr_settings();
  no_adhesion.adhesion = false;
  EXPECT_THROW(JkrSpringsModel(kSilica, no_adhesion), InputError);
  ModelSettings coarse = jkr_settings();
  coarse.time_step = 1e-10;  // t_c / 20 = 84 ps
  try {
    JkrSpringsModel law(kSilica, coarse);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("model.time_step"), std::string::npos) << e.what();
  }
  Material wide = kSilica;
  wide.rolling_yield_distance = 1e-7;  // beyond a0 = 19 nm
  EXPECT_THROW(JkrSpringsModel(wide, jkr_settings()), InputError);
  try {
    pair_run(2.0 * kR + 1e-9, {}, {}, jkr_settings(), 1, {}, {}, 1e-10 / kR);  // skin 0.1 nm < delta_c
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("engine.skin"), std::string::npos) << e.what();
  }
  try {
    require_ringl2012(jkr_settings(), "dustsim run");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("model.contact = \"jkr-dt\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dustsim
