// Study files: the reference study's grids as the examples carry them, seeds
// per value, and varying the rotations alone (docs/sweeps.md).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>

#include "core/error.hpp"
#include "support/temp_path.hpp"
#include "sweep/study.hpp"

namespace dustsim {
namespace {

std::string example(const std::string& name) { return std::string(DUSTSIM_SOURCE_DIR) + "/examples/ringl2012/" + name; }

// The distinct values of a varied key over the jobs.
std::set<double> values_of(const Study& s, const std::string& key) {
  std::set<double> out;
  for (const StudyJob& j : s.jobs) out.insert(j.point.at(key).get<double>());
  return out;
}

std::string write_study(const std::string& name, const std::string& text) {
  const std::string path = test::temp_path(name);
  std::ofstream(path) << text;
  return path;
}

TEST(ReferenceStudies, EveryExampleLoadsInFullAndQuick) {
  for (const char* f : {"phase-diagram.toml", "compaction.toml", "fragments.toml", "size.toml", "figure1.toml",
                        "figure2.toml", "figure7.toml", "rolling-cap.toml", "settle-check.toml",
                        "reproduction-baverage.toml"}) {
    EXPECT_NO_THROW(load_study(example(f), false)) << f;
    EXPECT_NO_THROW(load_study(example(f), true)) << f;
  }
  // Studies of examples/ outside the reference's.
  for (const char* f : {"aggregates.toml"}) {
    const std::string path = std::string(DUSTSIM_SOURCE_DIR) + "/examples/" + f;
    EXPECT_NO_THROW(load_study(path, false)) << f;
    EXPECT_NO_THROW(load_study(path, true)) << f;
  }
}

// The reference's average over b (its eq. 17) at Table 1's six velocities and
// at 2 and 17 m/s needs b = 0, 0.2, 0.4, 0.6, 0.8 and 0.9 R at each: the
// b-average study adds what the central, peripheral and phase studies lack
// for seed 1, and runs nothing they already run (docs/reproduction.md).
TEST(ReferenceStudies, TheBAverageCompletesEveryBAtItsVelocities) {
  std::set<std::pair<double, double>> others, added;  // (v, b) of seed 1
  for (const char* f : {"reproduction-central.toml", "reproduction-peripheral.toml", "reproduction-phase.toml"})
    for (const StudyJob& j : load_study(example(f), false).jobs)
      if (j.point.at("seed").get<int>() == 1) others.insert({j.point.at("v").get<double>(), j.point.at("b").get<double>()});
  for (const StudyJob& j : load_study(example("reproduction-baverage.toml"), false).jobs) {
    const std::pair<double, double> vb{j.point.at("v").get<double>(), j.point.at("b").get<double>()};
    EXPECT_EQ(others.count(vb), 0u) << j.id << " runs again what another study runs";
    added.insert(vb);
  }
  for (double v : {2.0, 4.93, 10.0, 17.0, 20.1, 35.0, 60.0, 85.0})
    for (double b : {0.0, 0.2, 0.4, 0.6, 0.8, 0.9})
      EXPECT_TRUE(others.count({v, b}) + added.count({v, b}) == 1) << "v " << v << " b " << b;
}

TEST(ExampleStudies, AggregatesCollideEveryFamilyAtEveryVelocity) {
  // Four families with three seeds at every v, and two friction controls with one.
  const std::string path = std::string(DUSTSIM_SOURCE_DIR) + "/examples/aggregates.toml";
  const Study s = load_study(path, false);
  std::map<std::string, std::set<double>> v_of;
  std::map<std::string, std::set<long long>> seeds_of;
  for (const StudyJob& j : s.jobs) {
    std::string family = j.point.at("kind").get<std::string>();
    if (j.point.contains("model.friction_regularization"))
      family += " c=" + std::to_string(j.point.at("model.friction_regularization").get<double>());
    v_of[family].insert(j.point.at("v").get<double>());
    seeds_of[family].insert(j.point.at("seed").get<long long>());
  }
  ASSERT_EQ(v_of.size(), 6u);
  for (const auto& [family, v] : v_of) EXPECT_EQ(v, (std::set<double>{1, 3, 10, 20, 40})) << family;
  for (const char* family : {"random", "bpca", "bcca", "bam2 c=0.040000"}) EXPECT_EQ(seeds_of[family].size(), 3u) << family;
  for (const char* family : {"random c=0.040000", "bam2 c=0.100000"}) EXPECT_EQ(seeds_of[family].size(), 1u) << family;
  EXPECT_EQ(s.jobs.size(), 4u * 5 * 3 + 2 * 5);
  for (const StudyJob& j : load_study(path, true).jobs) EXPECT_EQ(j.point.at("n").get<double>(), 128) << j.id;
}

TEST(ReferenceStudies, GridsHitTheReferencePoints) {
  const std::set<double> b_grid{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
  // Compaction: every 1 m/s from 1 to 10, then 14, 20, 30, 50.
  const Study compaction = load_study(example("compaction.toml"), false);
  EXPECT_EQ(values_of(compaction, "v"), (std::set<double>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 14, 20, 30, 50}));
  EXPECT_EQ(values_of(compaction, "b"), b_grid);
  // Fragments: Table 1's 29, 59, 118, 206, 353, 500 v_frag at every b of the phase diagram.
  const Study fragments = load_study(example("fragments.toml"), false);
  EXPECT_EQ(values_of(fragments, "v"), (std::set<double>{4.93, 10.0, 20.1, 35.0, 60.0, 85.0}));
  EXPECT_EQ(values_of(fragments, "b"), b_grid);
  const Study phase = load_study(example("phase-diagram.toml"), false);
  EXPECT_EQ(*values_of(phase, "v").begin(), 1.0);
  EXPECT_EQ(*values_of(phase, "v").rbegin(), 85.0);
  EXPECT_EQ(values_of(phase, "b"), b_grid);
  for (const Study* s : {&compaction, &fragments, &phase}) EXPECT_EQ(s->jobs.size() % 8, 0u) << s->name;
}

TEST(ReferenceStudies, SizeStudyRunsEightSeedsAndFiveAtTheLargestSize) {
  const Study size = load_study(example("size.toml"), false);
  std::map<double, std::set<long long>> seeds;
  for (const StudyJob& j : size.jobs) seeds[j.point.at("n").get<double>()].insert(j.point.at("seed").get<long long>());
  ASSERT_EQ(seeds.size(), 3u);
  EXPECT_EQ(seeds[7200].size(), 8u);
  EXPECT_EQ(seeds[57000].size(), 8u);
  EXPECT_EQ(seeds[250000].size(), 5u);
  EXPECT_EQ(size.jobs.size(), 6u * (8 + 8 + 5));
}

TEST(Study, SeedsVaryRotationKeepsTheClustersAndVariesTheRotationSeed) {
  const std::string path = write_study("rotations.toml", R"(
[study]
name = "rotations"
seeds = 3
seeds_vary = "rotation"
[vary]
v = [5.0]
n = [60]
)");
  const Study s = load_study(path, false);
  ASSERT_EQ(s.jobs.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(s.jobs[k].point.at("rotation_seed"), k + 1);
    EXPECT_FALSE(s.jobs[k].point.contains("seed"));
    EXPECT_EQ(s.jobs[k].overrides.back(), "collision.rotation_seed=" + std::to_string(k + 1));
    EXPECT_EQ(s.jobs[k].id, "n60_v5_r" + std::to_string(k + 1));  // keys in TOML table order (sorted)
  }
  EXPECT_EQ(s.manifest()["seeds_vary"], "rotation");
}

// A point's array is an axis of its own, and its keys replace the study's
// axes of the same name: the 7200-grain point runs two speeds, not three.
TEST(Study, APointsOwnAxesReplaceTheStudysAxesOfTheSameKey) {
  const std::string path = write_study("point-axes.toml", R"(
[study]
name = "point-axes"
seeds = 2
[study.seeds_for.v]
"1.0" = 1
[vary]
v = [1.0, 3.0, 10.0]
n = [60]
[[points]]
"model.contact" = "ringl2012"
[[points]]
"model.contact" = "jkr-dt"
n = 80
v = [3.0, 10.0]
)");
  const Study s = load_study(path, false);
  // Point 1: 3 speeds x 1 n, seeds 1 + 2 + 2; point 2: 2 speeds, n = 80, 2 + 2.
  ASSERT_EQ(s.jobs.size(), 5u + 4u);
  EXPECT_EQ(s.jobs[0].id, "contactringl2012_n60_v1_s1");
  EXPECT_EQ(s.jobs[1].id, "contactringl2012_n60_v3_s1");
  EXPECT_EQ(s.jobs[5].id, "contactjkr-dt_n80_v3_s1");
  EXPECT_EQ(s.jobs[5].point.at("n"), 80);
  EXPECT_EQ(s.jobs.back().id, "contactjkr-dt_n80_v10_s2");
  for (const StudyJob& job : s.jobs) {
    // Each key set once: the point's value, not the study's axis beside it.
    int n_overrides = 0;
    for (const std::string& o : job.overrides) n_overrides += o.rfind("n=", 0) == 0 ? 1 : 0;
    EXPECT_EQ(n_overrides, 1) << job.id;
  }
}

TEST(Study, ListedPointsTakeTheProductOfVaryAndTheirOwnSeeds) {
  const std::string path = write_study("points.toml", R"(
[study]
name = "points"
seeds = 2
[[points]]
v = 5.0
b = 0.0
[[points]]
v = 17.0
b = 0.8
seeds = 3
[vary]
boundary = ["periodic", "open"]
n = [60]
)");
  const Study s = load_study(path, false);
  // 2 points x 2 boundaries x (2 or 3 seeds).
  ASSERT_EQ(s.jobs.size(), 2u * 2 + 2u * 3);
  EXPECT_EQ(s.jobs[0].id, "b0_v5_boundaryperiodic_n60_s1");
  EXPECT_EQ(s.jobs[0].point.at("v"), 5.0);
  EXPECT_EQ(s.jobs[0].point.at("boundary"), "periodic");
  EXPECT_EQ(s.jobs.back().point.at("b"), 0.8);
  EXPECT_EQ(s.jobs.back().point.at("seed"), 3);
  EXPECT_EQ(s.jobs.back().point.at("boundary"), "open");
}

TEST(Study, AJobsPresetReplacesTheStudysMaterialAndTimeStep) {
  // The study's config spells out a surface energy and silica's 50 ps (which
  // load_study would refuse for ice at 5 m/s): each job's varied preset replaces
  // them with its own material and time step; the study's other keys stay.
  const std::string path = write_study("materials.toml", R"(
[study]
name = "materials"
[vary]
"material.preset" = ["silica", "ice"]
[config.material]
surface_energy = 0.07
[config.model]
time_step = 5e-11
[config.collision]
speed = 3.0
)");
  const Study s = load_study(path, false);
  ASSERT_EQ(s.jobs.size(), 2u);
  std::set<std::string> presets;
  for (const StudyJob& job : s.jobs) {
    const Config c = s.job_config(job);
    presets.insert(c.material.name);
    const bool ice = c.material.name == "ice";
    EXPECT_DOUBLE_EQ(c.material.surface_energy, ice ? 0.1 : 0.025) << job.id;
    EXPECT_DOUBLE_EQ(c.model.time_step, ice ? 5e-12 : 5e-11) << job.id;
    EXPECT_DOUBLE_EQ(c.collision.speed, 3.0) << job.id;
  }
  EXPECT_EQ(presets, (std::set<std::string>{"ice", "silica"}));
}

TEST(Study, BadSeedSettingsAreInputErrors) {
  const auto error_of = [](const std::string& name, const std::string& text) {
    try {
      load_study(write_study(name, text), false);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("vary.toml", "[study]\nseeds_vary = \"clusters\"\n[vary]\nv = [1.0]\n").find("study.seeds_vary"),
            std::string::npos);
  EXPECT_NE(error_of("for.toml", "[study.seeds_for.b]\n\"0.5\" = 2\n[vary]\nv = [1.0]\n").find("names no key of [vary]"),
            std::string::npos);
  EXPECT_NE(error_of("count.toml", "[study.seeds_for.v]\n\"1.0\" = 0\n[vary]\nv = [1.0]\n").find("seeds >= 1"),
            std::string::npos);
  EXPECT_NE(error_of("points.toml", "points = 3\n").find("must be an array of tables"), std::string::npos);
  EXPECT_NE(error_of("point-seeds.toml", "[[points]]\nv = 1.0\nseeds = 0\n").find("points[0].seeds = 0"),
            std::string::npos);
  EXPECT_NE(error_of("point-axis.toml", "[[points]]\nv = []\n").find("points[0].v"), std::string::npos);
  EXPECT_NE(error_of("point-nested.toml", "[[points]]\nv = [[1.0]]\n").find("values must be scalars"),
            std::string::npos);
}

}  // namespace
}  // namespace dustsim
