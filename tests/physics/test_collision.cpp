// Collisions of small porous clusters through the whole pipeline: set-up,
// outcome (sticking vs fragmentation), conservation and reproducibility.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/outcome.hpp"
#include "contact/derived_constants.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "experiments/collision_job.hpp"
#include "experiments/run_files.hpp"
#include "io/checkpoint.hpp"
#include "io/grain_file.hpp"
#include "generate/collision_setup.hpp"
#include "support/temp_path.hpp"

namespace dustsim {
namespace {

// Small clusters are mostly surface: their mean local filling factor stays
// below ~0.19 inside the reference's volume fraction, so they aim at 0.17.
CollisionSpec small(double v, std::size_t n = 150) {
  CollisionSpec s;
  s.grains = n;
  s.filling_factor = 0.17;
  s.speed = v;
  s.box = 2e-4;
  s.seed = 3;
  return s;
}

// The centre of mass of the grains of one original cluster.
Vec3 centre_of(const Particles& p, int origin) {
  Vec3 sum;
  double mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.origin[i] == origin) {
      sum += p.mass[i] * p.position[i];
      mass += p.mass[i];
    }
  return sum / mass;
}

Simulation simulate(const CollisionSetup& setup, double duration, int threads = 1) {
  const ModelSettings m;
  Simulation sim(setup.particles, setup.box, ContactModel(silica(), m), {0.2e-6, threads});
  sim.run(static_cast<std::uint64_t>(duration / m.time_step));
  return sim;
}

TEST(CollisionSetup, ClustersStartJustOutOfContactAtTheirSpeeds) {
  const CollisionSetup s = set_up_collision(silica(), small(5.0));
  const Particles& p = s.particles;
  ASSERT_EQ(p.size(), 300u);
  double closest = 1e300;
  Vec3 momentum;
  for (std::size_t i = 0; i < p.size(); ++i) {
    momentum += p.mass[i] * p.velocity[i];
    EXPECT_NEAR(p.velocity[i].x, p.origin[i] == 0 ? 2.5 : -2.5, 1e-12);
    if (p.origin[i] != 0) continue;
    for (std::size_t j = 0; j < p.size(); ++j)
      if (p.origin[j] == 1) closest = std::min(closest, norm(p.position[i] - p.position[j]) - 2 * 0.76e-6);
  }
  // The nearest surfaces are the 1 % R gap apart.
  EXPECT_NEAR(closest, 0.01 * 0.76e-6, 1e-6 * 0.76e-6);
  EXPECT_LT(norm(momentum), 1e-12 * 300 * p.mass[0] * 2.5);  // centre-of-mass frame
}

TEST(CollisionSetup, ImpactParameterIsMeasuredAgainstTheFixedRadius) {
  // b = (b/R) R with R the clusters' fixed radius: the reference's 28 um rule
  // (28e-6 (150/7200)^(1/3) = 7.70 um), then a radius set by hand. Rotation
  // about the centres of mass keeps them, so their offset after placement is b
  // along y and nothing along z.
  for (const double radius : {0.0, 7e-6}) {
    CollisionSpec spec = small(5.0);
    spec.impact_parameter = 0.5;
    spec.cluster_radius = radius;
    const CollisionSetup s = set_up_collision(silica(), spec);
    const double R = radius > 0.0 ? radius : 28e-6 * std::cbrt(150.0 / 7200.0);
    const Vec3 offset = centre_of(s.particles, 0) - centre_of(s.particles, 1);
    EXPECT_NEAR(offset.y, 0.5 * R, 1e-6 * R) << "R = " << R;
    EXPECT_NEAR(offset.z, 0.0, 1e-6 * R);
    EXPECT_LT(offset.x, 0.0);  // A on the left
    EXPECT_NEAR(s.cluster_radius, R, 1e-9 * R);
    EXPECT_NEAR(s.impact_offset, 0.5 * R, 1e-9 * R);
    for (const ClusterInfo& c : s.clusters) EXPECT_NEAR(c.cluster_radius, R, 1e-9 * R);
  }
}

TEST(CollisionSetup, RotationSeedVariesTheRotationsAlone) {
  CollisionSpec a = small(5.0, 100), b = a;
  b.rotation_seed = 5;
  const CollisionSetup sa = set_up_collision(silica(), a), sb = set_up_collision(silica(), b);
  // The same two clusters (seeds from the master seed), other rotations.
  EXPECT_EQ(sa.seeds.cluster_a, sb.seeds.cluster_a);
  EXPECT_EQ(sa.seeds.cluster_b, sb.seeds.cluster_b);
  EXPECT_NE(sa.seeds.rotation, sb.seeds.rotation);
  EXPECT_EQ(sa.clusters[0].structure.radius_of_gyration, sb.clusters[0].structure.radius_of_gyration);
  EXPECT_FALSE(sa.particles.position[5] == sb.particles.position[5]);
}

// Unequal partners (docs/collision.md, "Unequal partners"): 600 grains against 100.
CollisionSpec unequal(double v) {
  CollisionSpec s = small(v, 600);
  s.grains_b = 100;
  s.filling_factor = 0.16;
  return s;
}

TEST(CollisionSetup, UnequalPartnersMeetInTheirCentreOfMassFrame) {
  CollisionSpec spec = unequal(5.0);
  spec.impact_parameter = 0.8;
  const CollisionSetup s = set_up_collision(silica(), spec);
  const Particles& p = s.particles;
  ASSERT_EQ(p.size(), 700u);
  EXPECT_EQ(s.clusters[0].structure.grains, 600u);
  EXPECT_EQ(s.clusters[1].structure.grains, 100u);
  // v_a = +v M_b / (M_a + M_b), v_b = -v M_a / (M_a + M_b): equal grains, so 5 x 1/7 and -5 x 6/7.
  Vec3 momentum;
  double mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(p.velocity[i].x, p.origin[i] == 0 ? 5.0 / 7.0 : -30.0 / 7.0, 1e-12);
    momentum += p.mass[i] * p.velocity[i];
    mass += p.mass[i];
  }
  EXPECT_LT(norm(momentum), 1e-12 * mass * 5.0);
  // b = (b/R) (R_a + R_b) / 2, each R the reference's 28 um (N/7200)^(1/3).
  const double R_a = 28e-6 * std::cbrt(600.0 / 7200.0), R_b = 28e-6 * std::cbrt(100.0 / 7200.0);
  EXPECT_NEAR(s.clusters[0].cluster_radius, R_a, 1e-9 * R_a);
  EXPECT_NEAR(s.clusters[1].cluster_radius, R_b, 1e-9 * R_b);
  EXPECT_NEAR(s.impact_offset, 0.8 * (R_a + R_b) / 2, 1e-9 * R_a);
  const Vec3 offset = centre_of(p, 0) - centre_of(p, 1);
  EXPECT_NEAR(offset.y, s.impact_offset, 1e-6 * R_a);
  // Along x the pair's centre of mass is the box centre.
  const double x_com = (600.0 * centre_of(p, 0).x + 100.0 * centre_of(p, 1).x) / 700.0;
  EXPECT_NEAR(x_com, spec.box / 2, 1e-6 * R_a);
}

TEST(CollisionSetup, CentreOfMassSplitInClosedForm) {
  const CentreOfMassSplit v = centre_of_mass_split(5.0, 7.2, 1.0);
  EXPECT_DOUBLE_EQ(v.a, 5.0 * 1.0 / 8.2);
  EXPECT_DOUBLE_EQ(v.b, -5.0 * 7.2 / 8.2);
  EXPECT_DOUBLE_EQ(v.a - v.b, 5.0);
  EXPECT_NEAR(7.2 * v.a + 1.0 * v.b, 0.0, 1e-15);
  const CentreOfMassSplit equal = centre_of_mass_split(5.0, 3.0, 3.0);
  EXPECT_EQ(equal.a, 2.5);
  EXPECT_EQ(equal.b, -2.5);
}

TEST(CollisionSetup, PartnersGivenAsEqualAreTheDefaultBitForBit) {
  CollisionSpec spec = small(5.0, 100), same = spec;
  spec.impact_parameter = same.impact_parameter = 0.7;
  same.grains_b = spec.grains;
  same.cluster_kind_b = spec.cluster_kind;
  const CollisionSetup a = set_up_collision(silica(), spec), b = set_up_collision(silica(), same);
  ASSERT_EQ(a.particles.size(), b.particles.size());
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    EXPECT_TRUE(a.particles.position[i] == b.particles.position[i]) << i;
    EXPECT_TRUE(a.particles.velocity[i] == b.particles.velocity[i]) << i;
  }
  EXPECT_EQ(a.impact_offset, b.impact_offset);
}

TEST(CollisionSetup, PartnerKindsAndErrorsNameTheirKeys) {
  CollisionSpec spec = small(5.0, 100);
  spec.grains_b = 64;
  spec.cluster_kind_b = "bcca";
  const CollisionSetup s = set_up_collision(silica(), spec);
  EXPECT_EQ(s.clusters[1].structure.grains, 64u);
  spec.grains_b = 100;  // not 2^k
  try {
    set_up_collision(silica(), spec);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "collision.grains_b") << e.what();
  }
  CollisionSpec radius = unequal(5.0);
  radius.cluster_radius = 1e-5;  // one radius cannot hold both partners at the reference's volume fraction
  EXPECT_THROW(set_up_collision(silica(), radius), InputError);
}

// Room to collide (docs/collision.md): a periodic box that cannot hold the
// partners is refused with the room needed; an open one is enlarged to it.
TEST(CollisionSetup, PeriodicBoxTooSmallIsRefusedWithTheRoomNeeded) {
  CollisionSpec spec = unequal(5.0);
  spec.box = 2e-5;
  try {
    set_up_collision(silica(), spec);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "collision.box");
    EXPECT_EQ(e.value(), "2e-05");
    EXPECT_NE(e.allowed().find("must be larger than 2 (r_a + r_b) + s = "), std::string::npos) << e.what();
  }
  spec.box = 2e-4;
  const CollisionSetup fits = set_up_collision(silica(), spec);
  EXPECT_EQ(fits.box.side, 2e-4);
  const double r_a = fits.clusters[0].structure.radius, r_b = fits.clusters[1].structure.radius;
  EXPECT_GT(fits.room_needed, 2 * (r_a + r_b));
  EXPECT_LT(fits.room_needed, 2 * (r_a + r_b) + (r_a + r_b) + 0.1e-6);  // s <= r_a + r_b + gap
}

TEST(CollisionSetup, OpenBoxTooSmallIsEnlargedToTheRoomNeeded) {
  CollisionSpec spec = unequal(5.0);
  spec.boundary = "open";
  spec.box = 2e-5;
  const CollisionSetup s = set_up_collision(silica(), spec);
  EXPECT_FALSE(s.box.periodic);
  EXPECT_EQ(s.box.side, s.room_needed);
  EXPECT_GT(s.box.side, 2e-5);
  for (const Vec3& x : s.particles.position) EXPECT_TRUE(s.box.contains(x));
  // Enlarging moves the pair with the box centre and changes nothing else.
  spec.box = s.room_needed;
  const CollisionSetup same = set_up_collision(silica(), spec);
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    EXPECT_TRUE(s.particles.position[i] == same.particles.position[i]) << i;
}

// At 1 m/s these clusters first touch near 3 us (their gap depends on their
// shape, which depends on delta_equ); by 8 us they have merged.
TEST(Collision, SlowCentralCollisionSticks) {
  const CollisionSetup s = set_up_collision(silica(), small(1.0));
  const Simulation sim = simulate(s, 8e-6);
  const CollisionOutcome o = analyze_outcome(sim.particles(), sim.box(), sim.contact_pairs());
  EXPECT_GT(o.asymmetry, kStickingThreshold);
  EXPECT_EQ(o.outcome, "sticking");
  // The largest fragment holds grains of both clusters.
  ASSERT_FALSE(o.large_fragments.empty());
  EXPECT_GT(o.large_fragments[0].grains_from[0], 50u);
  EXPECT_GT(o.large_fragments[0].grains_from[1], 50u);
}

TEST(Collision, FastCentralCollisionFragmentsAndConservesGrainsAndMomentum) {
  const CollisionSetup s = set_up_collision(silica(), small(80.0));
  const Simulation sim = simulate(s, 1e-6);
  const CollisionOutcome o = analyze_outcome(sim.particles(), sim.box(), sim.contact_pairs());
  EXPECT_LT(o.asymmetry, kStickingThreshold);
  EXPECT_EQ(o.outcome, "fragmentation");
  EXPECT_GT(o.destruction, 0.3);
  std::size_t total = 0;
  for (auto n : o.fragment_sizes) total += n;
  EXPECT_EQ(total, 300u);
  Vec3 momentum;
  double scale = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) {
    momentum += sim.particles().mass[i] * sim.particles().velocity[i];
    scale += sim.particles().mass[i] * norm(sim.particles().velocity[i]);
  }
  EXPECT_LT(norm(momentum), 1e-12 * scale);
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CollisionJob, SameSeedAndThreadsReproduceExactly) {
  Config c;
  c.collision = small(10.0, 80);
  c.collision.duration = 2e-7;
  c.output.thermo_every = 1000;
  c.output.pictures = false;
  c.output.snapshot_times = {1e-7};
  const test::ScratchDir scratch_a("job-a"), scratch_b("job-b");
  const std::string &a = scratch_a.path(), &b = scratch_b.path();
  const nlohmann::json ra = run_collision_job(c, {a, false, {}});
  const nlohmann::json rb = run_collision_job(c, {b, false, {}});
  for (const char* key : {"n1", "n2", "n_s", "x", "outcome", "filling_factor", "fragment_sizes", "contacts", "energies"})
    EXPECT_EQ(ra[key], rb[key]) << key;
  EXPECT_EQ(read_all(a + "/final.grains"), read_all(b + "/final.grains"));
  EXPECT_EQ(read_all(a + "/timeseries.csv"), read_all(b + "/timeseries.csv"));
  for (const char* f : {"results.json", "timeseries.csv", "initial.grains", "final.grains", "snapshot-000002000.dump",
                        "snapshot-000002000.xyz", "snapshot-000004000.dump"})
    EXPECT_TRUE(std::filesystem::exists(a + "/" + f)) << f;
  for (const char* key : {"wall_seconds", "grain_steps_per_second", "config", "code", "seeds", "clusters",
                          "cluster_radius", "impact_offset"})
    EXPECT_TRUE(ra.contains(key)) << key;
}

TEST(CollisionJob, UnequalPartnersReportTheirGrowth) {
  Config c;
  c.collision = unequal(5.0);
  c.collision.duration = 3e-7;
  c.output.pictures = false;
  c.output.dumps = false;
  const test::ScratchDir scratch("job-unequal");
  const nlohmann::json r = run_collision_job(c, {scratch.path(), false, {}});
  const nlohmann::json& g = r.at("partners");
  EXPECT_EQ(g.at("grains"), nlohmann::json({600, 100}));
  EXPECT_EQ(g.at("larger"), 0);
  EXPECT_EQ(g.at("smaller"), 1);
  const double n1 = r.at("n1").get<double>();
  EXPECT_DOUBLE_EQ(g.at("largest_over_larger").get<double>(), n1 / 600.0);
  EXPECT_DOUBLE_EQ(g.at("growth_efficiency").get<double>(), (n1 - 600.0) / 100.0);
  const auto from = r.at("large_fragments").at(0).at("grains_from").get<std::vector<std::size_t>>();
  EXPECT_EQ(g.at("transfer_grains"), from.at(1));
  EXPECT_DOUBLE_EQ(g.at("transfer_fraction").get<double>(), static_cast<double>(from.at(1)) / 100.0);
  EXPECT_EQ(r.at("clusters").at(1).at("n"), 100);
  EXPECT_EQ(r.at("box").at("enlarged"), false);
}

// results.json labels the material's reading of the reference by its values
// and gives v_sound (eq. 10) for the run's own clusters and for the
// reference's n_c = 2 x 7475, and the three filling-factor readings.
TEST(CollisionJob, ResultsCarryTheReadingTheSoundSpeedAndTheFillingReadings) {
  for (const char* preset : {"silica", "silica-printed", "ice"}) {
    Config c;
    c.collision = small(5.0, 60);
    c.collision.filling_factor = 0.15;
    c.collision.duration = 5e-8;
    c.run.stop_when_settled = false;
    c.material = material_preset(preset);
    c.model.time_step = preset_time_step(preset);
    if (std::string(preset) == "ice") c.collision.cluster_radius = 0;
    c.output.pictures = false;
    c.output.dumps = false;
    const test::ScratchDir scratch(std::string("job-reading-") + preset);
    const nlohmann::json r = run_collision_job(c, {scratch.path(), false, {}});
    const std::string reading = reference_reading(c.material);
    EXPECT_EQ(r.at("material_reading"), reading.empty() ? nlohmann::json(nullptr) : nlohmann::json(reading)) << preset;
    const double nc = r.at("clusters").at(0).at("contacts").get<double>() + r.at("clusters").at(1).at("contacts").get<double>();
    const nlohmann::json& vs = r.at("v_sound");
    EXPECT_EQ(vs.at("contacts").get<double>(), nc);
    EXPECT_DOUBLE_EQ(vs.at("value").get<double>(), (1 - 2 / nc) * derive(c.material).sound_speed_factor);
    EXPECT_DOUBLE_EQ(vs.at("reference_value").get<double>(), sound_speed(c.material, 2 * 7475.0));
    const nlohmann::json& f = r.at("filling_factor_readings");
    EXPECT_DOUBLE_EQ(f.at("largest_fragment").get<double>(), r.at("filling_factor").get<double>());
    EXPECT_GT(f.at("all_grains").get<double>(), 0.0);
    EXPECT_EQ(f.at("significant_fragment_fraction"), 0.01);
  }
  EXPECT_NEAR(sound_speed(silica(), 2 * 7475.0), 19.86, 0.005);  // the reference's printed value
}

// A collision job of `spec` in an open box, without pictures or dumps.
Config open_box_job(const CollisionSpec& spec) {
  Config c;
  c.collision = spec;
  c.collision.boundary = "open";
  c.output.pictures = false;
  c.output.dumps = false;
  return c;
}

TEST(CollisionJob, EnlargedOpenBoxIsRecordedAndResumes) {
  Config c = open_box_job(small(10.0, 60));
  c.collision.filling_factor = 0.15;
  c.collision.box = 1e-5;
  c.collision.duration = 4e-7;
  c.run.stop_when_settled = false;
  const test::ScratchDir whole("job-open-whole"), parts("job-open-parts");
  const nlohmann::json r = run_collision_job(c, {whole.path(), false, {}});
  const double side = r.at("box").at("side").get<double>();
  EXPECT_EQ(r.at("box").at("enlarged"), true);
  EXPECT_EQ(r.at("box").at("requested"), 1e-5);
  EXPECT_EQ(side, r.at("box").at("room_needed").get<double>());
  EXPECT_EQ(r.at("config").at("collision").at("box").get<double>(), side);
  // Stopped at the first poll, then resumed from its own config.toml: the same end, bit for bit.
  JobOptions stop{parts.path(), false, {}, [] { return true; }};
  EXPECT_THROW(run_collision_job(c, stop), Interrupted);
  const Config again = load_run_config(parts.path());
  EXPECT_EQ(again.collision.box, side);
  const nlohmann::json resumed = run_collision_job(again, {parts.path(), true, {}});
  EXPECT_GT(resumed.at("resumed_from_step").get<std::uint64_t>(), 0u);
  EXPECT_EQ(read_all(whole.path() + "/final.grains"), read_all(parts.path() + "/final.grains"));
  EXPECT_EQ(resumed.at("box"), r.at("box"));
}

// An open box takes fragments out: the energy they carry leaves the run but
// is not dissipated. results.json books it as energies.escaped, and
// energies.dissipated = initial - remaining - escaped then matches the losses
// booked by mechanism (docs/model.md, "Energy by mechanism") as in a closed
// box: within 0.5 % at 40 m/s (measured -0.04 % with 150 grains; counting the
// escaped energy as dissipated put it 8 % above the booked losses).
TEST(CollisionJob, EscapedEnergyIsNotDissipated) {
  Config c = open_box_job(small(40.0, 150));
  c.collision.duration = 8e-6;
  c.run.settle_window = 1e-6;
  c.engine.energy_by_mechanism = true;
  const test::ScratchDir dir("job-open-escaped");
  const nlohmann::json r = run_collision_job(c, {dir.path(), false, {}});
  ASSERT_GT(r.at("escaped").at("grains").get<int>(), 0);
  const nlohmann::json& e = r.at("energies");
  const double escaped = e.at("escaped").get<double>(), dissipated = e.at("dissipated").get<double>();
  EXPECT_GT(escaped, 0.0);
  const double remaining = e.at("kinetic_translational").get<double>() + e.at("kinetic_rotational").get<double>() +
                           e.at("contact").get<double>();
  EXPECT_NEAR(e.at("initial_total").get<double>(), remaining + escaped + dissipated,
              1e-12 * e.at("initial_total").get<double>());
  EXPECT_NEAR(r.at("dissipated").at("total").get<double>(), dissipated, 5e-3 * dissipated);
}

// Under the jkr-dt law a contact holds at negative overlap: final.grains
// carries the formed contacts by grain id, and `analyze` (analyze_state with
// state_contacts) finds the run's own fragments and contact count from it,
// where the overlaps alone miss the stretched contacts. A jkr-dt state
// without its contacts is refused, naming the file.
TEST(CollisionJob, JkrSpringsStatesCarryTheirContacts) {
  Config c;
  c.collision = small(10.0, 80);
  c.collision.duration = 1e-6;
  c.model.contact = kJkrSpringsLaw;
  c.model.time_step = 5e-11;
  c.run.stop_when_settled = false;
  c.output.pictures = false;
  c.output.dumps = false;
  const test::ScratchDir dir("job-jkr-contacts");
  const nlohmann::json r = run_collision_job(c, {dir.path(), false, {}});
  const std::string path = dir.path() + "/final.grains";
  GrainFile f = read_grain_file(path);
  EXPECT_EQ(f.metadata.at("contact_law"), kJkrSpringsLaw);
  const Box box = state_box(f, path);
  const ContactList contacts = state_contacts(f, box, path);
  EXPECT_EQ(contacts.size(), r.at("contacts").get<std::size_t>());
  const std::size_t overlapping = find_contacts(f.particles, box).size();
  EXPECT_LT(overlapping, contacts.size()) << "no contact held at negative overlap";
  const nlohmann::json a = analyze_state(f.particles, box, contacts, 0, 0.0, "", c.output, c.material);
  for (const char* key : {"n1", "n2", "n_s", "x", "outcome", "fragment_sizes", "contacts"})
    EXPECT_EQ(a.at(key), r.at(key)) << key;
  // The same fragment (equal sizes go by their smallest grain id), its grains
  // summed in the file's order, not the engine's: equal to round-off.
  EXPECT_NEAR(a.at("filling_factor").get<double>(), r.at("filling_factor").get<double>(),
              1e-12 * r.at("filling_factor").get<double>());
  f.metadata.erase("contacts");
  EXPECT_THROW(state_contacts(f, box, path), InputError);
}

}  // namespace
}  // namespace dustsim

namespace dustsim {

// The run folder as a contract (docs/robustness.md, "Run folders").
namespace {

// A short job with checkpoints every 1000 steps: 3000 steps of 50 ps, the
// clusters still apart at 1 m/s (they first touch near 3 us).
Config folder_job(std::uint64_t seed) {
  Config c;
  c.collision = small(1.0, 60);
  c.collision.filling_factor = 0.15;  // 60 grains inside the reference's volume fraction
  c.collision.seed = seed;
  c.collision.duration = 1.5e-7;
  c.run.stop_when_settled = false;
  c.output.pictures = false;
  c.output.dumps = false;
  c.output.checkpoint_every = 1000;
  return c;
}

// The InputError message of `f`, or "" if it throws none.
template <class F>
std::string input_error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RunFolder, AnotherRunsFolderIsRefusedUnlessOverwritten) {
  const test::ScratchDir dir("folder-overwrite");
  run_collision_job(folder_job(1), {dir.path(), false, {}});
  const std::string before = read_all(dir / "results.json");
  ASSERT_TRUE(std::filesystem::exists(dir / "checkpoint.bin"));
  Config other = folder_job(3);
  other.output.checkpoint_every = 0;
  const std::string why = input_error_of([&] { run_collision_job(other, {dir.path(), false, {}}); });
  EXPECT_NE(why.find("holds another run's files"), std::string::npos) << why;
  EXPECT_NE(why.find("--overwrite"), std::string::npos) << why;
  EXPECT_EQ(read_all(dir / "results.json"), before);  // nothing lost
  JobOptions overwrite{dir.path(), false, {}};
  overwrite.overwrite = true;
  const nlohmann::json r = run_collision_job(other, overwrite);
  EXPECT_EQ(r.at("config").at("collision").at("seed"), 3);
  // The old run's checkpoint went with its other files: a later --resume cannot bring seed 1 back.
  EXPECT_FALSE(std::filesystem::exists(dir / "checkpoint.bin"));
}

TEST(RunFolder, ResumeRefusesAnotherRunsCheckpointAndEditedSettings) {
  const test::ScratchDir a("folder-a"), b("folder-b");
  run_collision_job(folder_job(1), {a.path(), false, {}});
  run_collision_job(folder_job(2), {b.path(), false, {}});
  const std::string own = read_all(a / "checkpoint.bin");
  std::filesystem::copy_file(b / "checkpoint.bin", a / "checkpoint.bin",
                             std::filesystem::copy_options::overwrite_existing);
  std::string why = input_error_of([&] { run_collision_job(load_run_config(a.path()), {a.path(), true, {}}); });
  EXPECT_NE(why.find("collision.seed = 1 (config.toml), 2 (checkpoint.bin)"), std::string::npos) << why;
  {
    std::ofstream back(a / "checkpoint.bin", std::ios::binary);
    back << own;
  }
  // config.toml edited (the speed, the time step): refused, naming the key.
  Config edited = load_run_config(a.path());
  edited.collision.speed = 10.0;
  edited.model.time_step = 2.5e-11;
  why = input_error_of([&] { run_collision_job(edited, {a.path(), true, {}}); });
  EXPECT_NE(why.find("collision.speed = 10 (config.toml), 1 (checkpoint.bin)"), std::string::npos) << why;
  EXPECT_NE(why.find("model.time_step"), std::string::npos) << why;
  // --set beside --resume: the trajectory's keys are refused, the duration and threads may change.
  why = input_error_of([&] { load_run_config(a.path(), {"v=3"}); });
  EXPECT_NE(why.find("collision.speed = 3 (--set), 1 (config.toml)"), std::string::npos) << why;
  const Config longer = load_run_config(a.path(), {"t_end=2e-7", "threads=2"});
  const nlohmann::json r = run_collision_job(longer, {a.path(), true, {}});
  EXPECT_EQ(r.at("steps").get<std::uint64_t>(), 4000u);
  EXPECT_EQ(load_run_config(a.path()).collision.duration, 2e-7);  // config.toml keeps the extension
  why = input_error_of([&] { run_collision_job(load_run_config(a.path(), {"t_end=5e-8"}), {a.path(), true, {}}); });
  EXPECT_NE(why.find("ends before the checkpoint's time"), std::string::npos) << why;
}

// The record keeps the settle window a run uses: the default (0, meaning
// 1e-5 s) and an explicit 1e-5 s, as configurations written before the
// default was 0 hold it, are one run; another window is another run.
TEST(RunFolder, TheDefaultSettleWindowAndAnExplicitOneOfItsValueAreOneRun) {
  const test::ScratchDir a("folder-window");
  run_collision_job(folder_job(1), {a.path(), false, {}});
  Config explicit_window = load_run_config(a.path());
  ASSERT_EQ(explicit_window.run.settle_window, 0.0);
  explicit_window.run.settle_window = kDefaultSettleWindow;
  explicit_window.collision.duration = 2e-7;
  EXPECT_EQ(run_collision_job(explicit_window, {a.path(), true, {}}).at("steps").get<std::uint64_t>(), 4000u);
  Config other = load_run_config(a.path());
  other.run.settle_window = 2e-5;
  other.collision.duration = 3e-7;
  const std::string why = input_error_of([&] { run_collision_job(other, {a.path(), true, {}}); });
  EXPECT_NE(why.find("run.settle_window = 2e-05 (config.toml), 1e-05 (checkpoint.bin)"), std::string::npos) << why;
}

TEST(RunFolder, CheckpointWithoutRecordResumesWithAWarning) {
  const test::ScratchDir whole("folder-whole"), old("folder-old");
  const nlohmann::json ref = run_collision_job(folder_job(1), {whole.path(), false, {}});
  JobOptions stop{old.path(), false, {}, [] { return true; }};
  EXPECT_THROW(run_collision_job(folder_job(1), stop), Interrupted);
  // As a checkpoint written before trajectory records existed.
  Checkpoint c = read_checkpoint(old / "checkpoint.bin");
  ASSERT_TRUE(c.metadata.contains("trajectory"));
  c.metadata.erase("trajectory");
  c.metadata.erase("touched");
  write_checkpoint(old / "checkpoint.bin", c);
  std::vector<std::string> warnings;
  JobOptions resume{old.path(), true, {}};
  resume.warn = [&](const std::string& w) { warnings.push_back(w); };
  const nlohmann::json r = run_collision_job(load_run_config(old.path()), resume);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("predates trajectory records"), std::string::npos) << warnings[0];
  EXPECT_EQ(r.at("warnings").size(), 1u);
  EXPECT_EQ(read_all(whole / "final.grains"), read_all(old / "final.grains"));
  // Undigested: whether the clusters touched before it is unknown, so no "no contact" claim.
  EXPECT_NE(r.at("outcome"), kNoContact);
}

TEST(RunFolder, ZeroStepsAreRefusedAndAMissIsNoContact) {
  const test::ScratchDir dir("folder-zero");
  Config c = folder_job(1);
  c.collision.duration = 1e-12;
  const std::string why = input_error_of([&] { run_collision_job(c, {dir.path(), false, {}}); });
  EXPECT_NE(why.find("collision.duration = 1e-12: is less than half a time step"), std::string::npos) << why;
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
  // 3000 steps at 1 m/s: the clusters never meet.
  const nlohmann::json r = run_collision_job(folder_job(1), {dir.path(), false, {}});
  EXPECT_EQ(r.at("outcome"), kNoContact);
}

TEST(RunFolder, ClustersThatMeetAreNotNoContact) {
  const test::ScratchDir dir("folder-meet");
  Config c = folder_job(1);
  c.collision.speed = 10.0;
  c.collision.duration = 8e-7;
  c.output.checkpoint_every = 0;
  const nlohmann::json r = run_collision_job(c, {dir.path(), false, {}});
  EXPECT_NE(r.at("outcome"), kNoContact);
  EXPECT_GT(r.at("contacts").get<std::size_t>(), 0u);
}

}  // namespace dustsim
