// One engine path for every contact law (contact/contact_law.hpp): a law
// with per-pair state (jkr-dt) and one without (the reference law) through
// the same parts, threads, face pairs and pairs across the periodic
// boundary, each giving the same bits at one, two and three threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "contact/contact_laws.hpp"
#include "contact/derived_constants.hpp"
#include "engine/force_schedule.hpp"
#include "core/error.hpp"
#include "engine/simulation.hpp"
#include "experiments/history_json.hpp"

namespace dustsim {
namespace {

constexpr double kBox = 2e-5;

ModelSettings settings_for(const char* law) {
  ModelSettings s;
  s.contact = law;
  return s;
}

// A block of 13 x 13 x 13 like grains (two parts of the force schedule) at
// the law's resting overlap, with random velocities and spins, centred on
// `centre` and folded into the periodic box.
Particles block(const Material& m, const ModelSettings& s, const Vec3& centre) {
  Particles p;
  std::uint64_t state = 2468;
  const auto uniform = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1.0p-53 * 2.0 - 1.0;
  };
  const Box box{kBox};
  const double spacing = 2.0 * m.grain_radius - resting_overlap(m, s);
  for (int x = 0; x < 13; ++x)
    for (int y = 0; y < 13; ++y)
      for (int z = 0; z < 13; ++z) {
        const Vec3 at = centre + spacing * Vec3{x - 6.0, y - 6.0, z - 6.0};
        p.add({box.fold(at.x), box.fold(at.y), box.fold(at.z)}, 0.3 * Vec3{uniform(), uniform(), uniform()},
              m.grain_radius, m.density, 0, 3e5 * Vec3{uniform(), uniform(), uniform()});
      }
  return p;
}

Simulation run_block(const char* law, const Vec3& centre, int threads) {
  const Material m = silica();
  const ModelSettings s = settings_for(law);
  SimulationSettings ss;
  ss.skin = 0.002 * m.grain_radius;  // 1.5 nm > delta_c: rebuilds every few dozen steps
  ss.threads = threads;
  Simulation sim(block(m, s, centre), Box{kBox, true}, make_contact_law(m, s), ss);
  sim.run(300);
  return sim;
}

TEST(OneEngine, BothLawsGiveTheSameBitsOnAnyThreadCount) {
  for (const char* law : {kRingl2012Law, kJkrSpringsLaw})
    for (const Vec3 centre : {Vec3{kBox / 2, kBox / 2, kBox / 2}, Vec3{0, 0, 0}}) {
      SCOPED_TRACE(std::string(law) + (centre.x == 0.0 ? ", at the box corner" : ", inside the box"));
      const Simulation one = run_block(law, centre, 1);
      ASSERT_EQ(one.law_name(), law);
      EXPECT_EQ(one.keeps_pair_state(), std::string(law) == kJkrSpringsLaw);
      EXPECT_GT(one.neighbors().builds(), 2u);
      ForceSchedule schedule;
      schedule.build(one.neighbors(), one.neighbors().reference_positions(), one.box());
      ASSERT_EQ(schedule.parts(), 2);
      std::size_t periodic = 0;
      for (int t = 0; t < schedule.parts(); ++t) periodic += schedule.part(t).periodic.size();
      EXPECT_EQ(periodic > 0, centre.x == 0.0);
      EXPECT_GT(one.contact_count(), 3000u);
      for (const int threads : {2, 3}) {
        const Simulation many = run_block(law, centre, threads);
        EXPECT_EQ(one.particles().id, many.particles().id) << threads;
        EXPECT_EQ(one.particles().position, many.particles().position) << threads;
        EXPECT_EQ(one.particles().velocity, many.particles().velocity) << threads;
        EXPECT_EQ(one.particles().spin, many.particles().spin) << threads;
        EXPECT_EQ(one.contact_count(), many.contact_count()) << threads;
        EXPECT_EQ(one.dissipated().total(), many.dissipated().total()) << threads;
        EXPECT_EQ(one.history_entries().size(), many.history_entries().size()) << threads;
      }
    }
}

// The engine's checkpoint record of the pairs' state is the law's, whatever
// the law: each formed contact's ids and Law::kStateValues numbers
// (jkr-dt's 7: two pointers and the twist), through the checkpoint's JSON
// and a Restart back to a run that goes on bit for bit as the uninterrupted
// one; a record of another width is refused naming the checkpoint history,
// and a law without state takes none.
TEST(OneEngine, TheHistoryRecordIsTheLawsAndRestartsBitForBit) {
  const Material m = silica();
  const ModelSettings s = settings_for(kJkrSpringsLaw);
  SimulationSettings ss;
  ss.skin = 0.002 * m.grain_radius;
  ss.threads = 2;
  const Vec3 centre{kBox / 2, kBox / 2, kBox / 2};
  Simulation whole(block(m, s, centre), Box{kBox, true}, make_contact_law(m, s), ss);
  whole.run(150);
  const std::vector<HistoryEntry> record = history_from_json(history_to_json(whole.history_entries()));
  ASSERT_GT(record.size(), 3000u);
  for (const HistoryEntry& e : record) ASSERT_EQ(e.values.size(), JkrSpringsModel::kStateValues);
  const Simulation::Restart restart{whole.steps(), whole.neighbors().reference_positions(), record,
                                    whole.dissipated(), whole.neighbors().builds()};
  Simulation resumed(whole.particles(), Box{kBox, true}, make_contact_law(m, s), ss, restart);
  EXPECT_EQ(resumed.contact_count(), whole.contact_count());
  whole.run(150);
  resumed.run(150);
  EXPECT_EQ(resumed.particles().position, whole.particles().position);
  EXPECT_EQ(resumed.particles().velocity, whole.particles().velocity);
  EXPECT_EQ(resumed.particles().spin, whole.particles().spin);
  EXPECT_EQ(resumed.contact_count(), whole.contact_count());

  Simulation::Restart narrow = restart;
  narrow.history[0].values.pop_back();
  try {
    Simulation bad(whole.particles(), Box{kBox, true}, make_contact_law(m, s), ss, narrow);
    ADD_FAILURE() << "a record of 6 numbers was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint history"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("keeps 7 per contact"), std::string::npos) << e.what();
  }
  const ModelSettings reference = settings_for(kRingl2012Law);
  EXPECT_THROW(Simulation(block(m, reference, centre), Box{kBox, true}, make_contact_law(m, reference), ss,
                          Simulation::Restart{0, block(m, reference, centre).position, record}),
               std::invalid_argument);
}

// A jkr-dt contact held apart across the periodic boundary: a dimer
// straddling the x = 0 face, pulled apart to near -delta_c and back, keeps
// its contact (its one history slot is read by both of its parts' copies)
// and moves as the same dimer inside the box does, to round-off.
TEST(OneEngine, AContactAcrossThePeriodicBoundaryHoldsApart) {
  const Material m = silica();
  const ModelSettings s = settings_for(kJkrSpringsLaw);
  const jkr::Scales scales = like_grain_scales(m);
  const double r = m.grain_radius, gap = 2.0 * r - scales.equilibrium_overlap();
  // (m/4) v^2 just below the work to pull the contact from equilibrium to its break.
  const double breaking =
      jkr::energy(jkr::breaking_radius(scales), scales) - jkr::energy(scales.equilibrium_radius, scales);
  const double v = 0.98 * std::sqrt(4.0 * breaking / derive(m).grain_mass);
  const auto dimer = [&](double x0) {
    Particles p;
    const Box box{kBox};
    p.add({box.fold(x0 - gap / 2), kBox / 2, kBox / 2}, {-v / 2, 0, 0}, r, m.density, 0, {1e5, 2e5, 0});
    p.add({box.fold(x0 + gap / 2), kBox / 2, kBox / 2}, {v / 2, 0, 0}, r, m.density, 1, {0, -1e5, 3e5});
    SimulationSettings ss;
    ss.skin = 0.1 * r;
    ss.sort_grains = false;
    ModelSettings undamped = s;
    undamped.damping = false;
    return Simulation(std::move(p), Box{kBox, true}, make_contact_law(m, undamped), ss);
  };
  Simulation across = dimer(0.0), inside = dimer(kBox / 2);
  double deepest = 0.0;
  for (int k = 0; k < 600; ++k) {
    across.step();
    inside.step();
    ASSERT_EQ(across.contact_count(), 1u) << "step " << k;
    const Particles& p = across.particles();
    const double d = norm(across.box().minimum_image(p.position[0] - p.position[1]));
    deepest = std::min(deepest, 2.0 * r - d);
  }
  EXPECT_LT(deepest, -0.9 * scales.critical_separation);
  const Vec3 da = across.box().minimum_image(across.particles().position[0] - across.particles().position[1]);
  const Vec3 di = inside.particles().position[0] - inside.particles().position[1];
  EXPECT_LT(norm(da - di), 1e-9 * r);
  EXPECT_LT(norm(across.particles().spin[0] - inside.particles().spin[0]), 1e-6 * norm(inside.particles().spin[0]));
  // The two dimers' coordinates round differently (near the faces against
  // the box's middle), and the springs' yields book energy as differences of
  // spring energies (before less after, every step at these spins): the
  // booked totals differ by about 1.5e-9 of their sum after 600 steps.
  EXPECT_NEAR(across.dissipated().total(), inside.dissipated().total(), 1e-8 * std::abs(inside.dissipated().total()));
}

}  // namespace
}  // namespace dustsim
