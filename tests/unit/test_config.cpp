// Configuration: strict keys, types, ranges, overrides.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "io/config.hpp"
#include "io/config_keys.hpp"

namespace dustsim {
namespace {

Config from_string(const std::string& text, std::vector<std::string> overrides = {}) {
  toml::table t = toml::parse(text);
  merge_layer(t, parse_overrides(overrides));  // as load_config does
  return read_config(t);
}

std::string error_of(const std::string& text, std::vector<std::string> overrides = {}) {
  try {
    from_string(text, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultsAreSilica) {
  const Config c = from_string("");
  EXPECT_EQ(c.material.name, "silica");
  EXPECT_DOUBLE_EQ(c.material.grain_radius, 0.76e-6);
  EXPECT_DOUBLE_EQ(c.model.time_step, 50e-12);
  EXPECT_TRUE(c.model.adhesion);
}

TEST(Config, PresetSetsItsMaterialAndTimeStep) {
  const Config c = from_string("", {"material.preset=ice"});
  EXPECT_EQ(c.material.name, "ice");
  EXPECT_DOUBLE_EQ(c.material.grain_radius, 0.1e-6);
  EXPECT_DOUBLE_EQ(c.model.time_step, 5e-12);
  // Keys given beside the preset win, in the file or on the command line.
  const Config file = from_string("[model]\ntime_step = 2e-12\n[material]\npreset = \"ice\"\n");
  EXPECT_DOUBLE_EQ(file.model.time_step, 2e-12);
  const Config set = from_string("[material]\npreset = \"ice\"\n", {"dt=4e-12", "material.surface_energy=0.19"});
  EXPECT_DOUBLE_EQ(set.model.time_step, 4e-12);
  EXPECT_DOUBLE_EQ(set.material.surface_energy, 0.19);
  EXPECT_EQ(set.material.name, "ice");
  // A run folder's config.toml reads back to the same configuration.
  const Config back = from_string(to_toml_text(set));
  EXPECT_EQ(to_json(back), to_json(set));
}

TEST(Config, PresetOverAFileReplacesTheFilesMaterialAndTimeStep) {
  // A file that spells out every key (as examples/config.toml and a run's
  // config.toml do: silica's material, here with gamma = 0.07, and 50 ps) under
  // --preset ice or --set material.preset=ice.
  Config file;
  file.material.surface_energy = 0.07;
  file.collision.speed = 3.0;
  const std::string every_key = to_toml_text(file);
  const Config ice = from_string(every_key, {"material.preset=ice"});
  EXPECT_EQ(to_json(ice)["material"], to_json(from_string("", {"material.preset=ice"}))["material"]);
  EXPECT_DOUBLE_EQ(ice.model.time_step, 5e-12);
  // The file's other keys stay, and keys beside the preset still override it.
  EXPECT_DOUBLE_EQ(ice.collision.speed, 3.0);
  const Config both = from_string(every_key, {"material.preset=ice", "material.surface_energy=0.19", "dt=4e-12"});
  EXPECT_DOUBLE_EQ(both.material.surface_energy, 0.19);
  EXPECT_DOUBLE_EQ(both.material.grain_radius, 0.1e-6);
  EXPECT_DOUBLE_EQ(both.model.time_step, 4e-12);
  // Without a preset among the overrides the file's material stands.
  const Config kept = from_string(every_key, {"dt=4e-11"});
  EXPECT_DOUBLE_EQ(kept.material.surface_energy, 0.07);
  EXPECT_DOUBLE_EQ(kept.model.time_step, 4e-11);
}

TEST(Config, IceWithSilicasTimeStepIsRefusedWithThePresetsOwn) {
  // At the default 5 m/s an ice contact lasts 0.75 ns: 50 ps is more than t_c/20.
  const std::string e = error_of("", {"material.preset=ice", "dt=5e-11"});
  EXPECT_NE(e.find("model.time_step = 5e-11: must be <= 3.77e-11 s"), std::string::npos) << e;
  EXPECT_NE(e.find("the \"ice\" preset's own is 5e-12 s"), std::string::npos) << e;
}

TEST(Config, FileValuesAndOverrides) {
  const Config c = from_string("[material]\ndensity = 2100\nsurface_energy = 0.1\n",
                               {"material.density=2200", "dt=2.5e-11", "model.friction=false"});
  EXPECT_DOUBLE_EQ(c.material.density, 2200);
  EXPECT_DOUBLE_EQ(c.material.surface_energy, 0.1);
  EXPECT_DOUBLE_EQ(c.model.time_step, 2.5e-11);
  EXPECT_FALSE(c.model.friction);
}

// The box's upper bound: positions in [0, L] resolve L 2^-52, which must stay
// below 1e-4 of delta_equ (136 m for silica, 3.011e-10 m).
TEST(Config, BoxMustResolveTheEquilibriumOverlap) {
  const double largest = max_resolved_box(silica());
  EXPECT_NEAR(largest, 1e-4 * 3.0107e-10 * std::ldexp(1.0, 52), 0.01);
  EXPECT_NEAR(largest, 135.6, 0.1);
  EXPECT_GT(max_resolved_box(ice()), 4 * largest);  // delta_equ 1.47e-9 m
  EXPECT_NO_THROW(from_string("", {"box=100"}));
  const std::string e = error_of("", {"box=1e6"});
  EXPECT_NE(e.find("collision.box = 1e+06: must be <= 136 m"), std::string::npos) << e;
  EXPECT_NE(e.find("0.74 of the equilibrium overlap"), std::string::npos) << e;
  Material no_adhesion = silica();
  no_adhesion.surface_energy = 0;  // no resting overlap: a thousandth of R_g instead
  EXPECT_NEAR(max_resolved_box(no_adhesion), 1e-4 * 0.76e-9 * std::ldexp(1.0, 52), 0.01);
}

TEST(Config, SnapshotAfterTheEndIsRefused) {
  EXPECT_NO_THROW(from_string("", {"t_end=2e-5", "output.snapshot_times=[1e-5, 2e-5]"}));
  const std::string e = error_of("", {"t_end=2e-5", "output.snapshot_times=[1e-5, 3e-5]"});
  EXPECT_NE(e.find("output.snapshot_times = 3e-05: must not exceed collision.duration = 2e-05 s"), std::string::npos)
      << e;
}

// Costs above 1e9 steps or 1e13 grain-steps need run.allow_long_run; the
// message gives the estimate. 1e9 steps exactly and 1e13 grain-steps exactly pass.
TEST(Config, AbsurdCostsAreRefusedWithTheEstimate) {
  std::string e = error_of("", {"dt=1e-30"});
  EXPECT_NE(e.find("model.time_step = 1e-30: gives a collision of 1.5e+25 steps"), std::string::npos) << e;
  EXPECT_NE(e.find("needs run.allow_long_run = true"), std::string::npos) << e;
  EXPECT_NO_THROW(from_string("", {"dt=1e-30", "run.allow_long_run=true"}));
  // 2 x 5e6 grains over 1e6 steps: 1e13 grain-steps, the limit itself.
  EXPECT_NO_THROW(from_string("", {"t_end=5e-5", "n=5000000"}));
  e = error_of("", {"t_end=5e-5", "n=5000001"});
  EXPECT_NE(e.find("collision.grains = 5000001: gives a collision of 1e+06 steps"), std::string::npos) << e;
  // Unequal partners count both: 5e6 + 6e6 grains.
  e = error_of("", {"t_end=5e-5", "n=5000000", "collision.grains_b=6000000"});
  EXPECT_NE(e.find("of 1.1e+07 grains"), std::string::npos) << e;
  EXPECT_NO_THROW(from_string("", {"t_end=5e-3", "dt=5e-12", "n=1"}));  // 1e9 steps
  e = error_of("", {"t_end=5.0001e-3", "dt=5e-12", "n=1"});
  EXPECT_NE(e.find("model.time_step = 5e-12"), std::string::npos) << e;
}

// An integer beyond 64 bits (the override parser keeps 2^64 as text) is named
// as out of range, not as "not an integer".
TEST(Config, IntegerBeyond64BitsNamesTheRange) {
  for (const std::string v : {"18446744073709551616", "1e19", "-1e19"}) {
    const std::string e = error_of("", {"seed=" + v});
    EXPECT_NE(e.find("is outside the integers a key holds, -2^63 to 2^63 - 1"), std::string::npos) << e;
  }
  EXPECT_NE(error_of("", {"seed=1.5"}).find("must be an integer"), std::string::npos);
  EXPECT_NE(error_of("", {"seed=\"12a\""}).find("must be an integer"), std::string::npos);
  EXPECT_EQ(from_string("", {"seed=9223372036854775807"}).collision.seed, 9223372036854775807ull);
}

// A huge value is shown by its start and its length, not whole.
TEST(Config, AHugeValueIsNotEchoedWhole) {
  const std::string huge(1000000, 'x');
  const std::string e = error_of("", {"collision.boundary=\"" + huge + "\""});
  EXPECT_LT(e.size(), 1000u) << e.size();
  EXPECT_NE(e.find("... (1000002 characters)"), std::string::npos) << e.substr(0, 400);
  EXPECT_NE(e.find("must be \"periodic\" or \"open\""), std::string::npos) << e.substr(0, 400);
}

TEST(Config, UnknownKeySuggestsNearest) {
  const std::string e = error_of("[material]\ndensty = 2100\n");
  EXPECT_NE(e.find("material.densty"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean material.density"), std::string::npos) << e;
  EXPECT_NE(error_of("[materail]\ndensity = 1\n").find("did you mean material"), std::string::npos);
}

TEST(Config, WrongTypesAndRangesNameTheKey) {
  EXPECT_NE(error_of("[material]\ndensity = \"heavy\"\n").find("material.density = 'heavy': must be a number"),
            std::string::npos);
  EXPECT_NE(error_of("", {"material.poisson_ratio=0.5"}).find("material.poisson_ratio = 0.5: must be in [0, 0.5)"),
            std::string::npos);
  EXPECT_NE(error_of("", {"dt=-1"}).find("model.time_step = -1"), std::string::npos);
  EXPECT_NE(error_of("", {"model.adhesion=3"}).find("must be true or false"), std::string::npos);
  EXPECT_NE(error_of("", {"material.preset=basalt"})
                .find("material.preset = \"basalt\": must be \"silica\", \"silica-printed\" or \"ice\""),
            std::string::npos);
  EXPECT_NE(error_of("", {"nonsense"}).find("expected key=value"), std::string::npos);
  EXPECT_NE(error_of("", {"material.density=[1,"}).find("not a valid TOML value"), std::string::npos);
  EXPECT_NE(error_of("material = 3\n").find("must be a table"), std::string::npos);
}

std::string source_file(const std::string& name) {
  std::ifstream in(std::string(DUSTSIM_SOURCE_DIR) + "/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Config, ExampleFileListsEveryKeyWithItsDefault) {
  // examples/config.toml documents every key: it must parse, and give the defaults.
  const Config file = load_config(std::string(DUSTSIM_SOURCE_DIR) + "/examples/config.toml", {});
  EXPECT_EQ(to_json(file), to_json(from_string("")));
}

TEST(Config, ReferenceFilesAreTheKeyTablesOutput) {
  // docs/config.md and examples/config.toml are `dustsim keys --format markdown | toml`:
  // regenerate them after changing a key (see docs/config.md).
  EXPECT_EQ(source_file("docs/config.md"), keys_markdown());
  EXPECT_EQ(source_file("examples/config.toml"), keys_example_toml());
}

TEST(Config, EveryKeyIsReadWrittenAndChecked) {
  // Each key of the table: its default lies within its limits, it appears in the
  // TOML and JSON writers, and setting it through a file reaches the Config.
  const Config defaults;
  EXPECT_NO_THROW(check_key_limits(defaults));
  const nlohmann::json j = to_json(defaults);
  const std::string toml_text = to_toml_text(defaults);
  std::set<std::string> aliases;
  for (const ConfigKey& k : config_keys()) {
    EXPECT_TRUE(j.at(k.section()).contains(k.name())) << k.key;
    EXPECT_NE(toml_text.find(k.name() + " = "), std::string::npos) << k.key;
    if (!k.alias.empty()) {
      EXPECT_TRUE(aliases.insert(k.alias).second) << "alias " << k.alias << " used twice";
    }
    EXPECT_FALSE(k.help.empty()) << k.key;
  }
  // Integers and reals reach their fields through the table.
  const Config c = from_string("[collision]\ngrains = 321\ncluster_radius = 3e-5\n[output]\nimage_size = 64\n");
  EXPECT_EQ(c.collision.grains, 321u);
  EXPECT_DOUBLE_EQ(c.collision.cluster_radius, 3e-5);
  EXPECT_EQ(c.output.image_size, 64);
}

TEST(Config, TomlTextReadsBackToTheSameConfig) {
  const Config c = from_string("[material]\ndensity = 2100.5\n", {"v=12.5", "output.snapshot_times=[1e-6, 2e-6]",
                                                                  "model.clip_repulsion=true", "seed=77"});
  EXPECT_EQ(to_json(from_string(to_toml_text(c))), to_json(c));
}

TEST(Config, TimeStepTooLargeForTheContactsIsRefused) {
  const std::string e = error_of("", {"dt=1e-9"});
  EXPECT_NE(e.find("model.time_step = 1e-09: must be <="), std::string::npos) << e;
  EXPECT_NO_THROW(from_string("", {"dt=1e-9", "model.allow_large_time_step=true"}));
}

// A short run needs no settle key: the default window (run.settle_window = 0,
// 1e-5 s) longer than the run is no error (the run goes to its end, marked
// unsettled); a window given longer than the run is.
TEST(Config, ShortRunsNeedNoSettleKeyButAGivenWindowMustFit) {
  const Config c = from_string("", {"t_end=3e-6"});
  EXPECT_EQ(c.run.settle_window, 0.0);
  EXPECT_EQ(settle_window(c.run), kDefaultSettleWindow);
  EXPECT_EQ(settle_window(from_string("", {"run.settle_window=2e-6"}).run), 2e-6);
  const std::string e = error_of("", {"t_end=3e-6", "run.settle_window=1e-5"});
  EXPECT_NE(e.find("run.settle_window = 1e-05: must not exceed collision.duration = 3e-06 s"), std::string::npos) << e;
  EXPECT_NO_THROW(from_string("", {"t_end=3e-6", "run.settle_window=1e-5", "run.stop_when_settled=false"}));
  // Ten contact times at least, for the default window as for a given one.
  EXPECT_NE(error_of("", {"run.settle_window=1e-9"}).find("must be at least ten contact times"), std::string::npos);
}

TEST(Config, CollisionAliases) {
  const Config c = from_string("", {"n=300", "phi=0.3", "v=12.5", "b=0.4", "t_end=2e-6", "seed=9", "threads=2", "box=1e-3",
                                    "run.settle_window=1e-6"});
  EXPECT_EQ(c.collision.grains, 300u);
  EXPECT_DOUBLE_EQ(c.collision.filling_factor, 0.3);
  EXPECT_DOUBLE_EQ(c.collision.speed, 12.5);
  EXPECT_DOUBLE_EQ(c.collision.impact_parameter, 0.4);
  EXPECT_DOUBLE_EQ(c.collision.duration, 2e-6);
  EXPECT_EQ(c.collision.seed, 9u);
  EXPECT_EQ(c.engine.threads, 2);
  EXPECT_DOUBLE_EQ(c.collision.box, 1e-3);
  EXPECT_NE(error_of("", {"b=2.2"}).find("collision.impact_parameter = 2.2: must be in [0, 2)"), std::string::npos);
  EXPECT_NE(error_of("", {"radius=-1e-6"}).find("collision.cluster_radius = -1e-06"), std::string::npos);
  EXPECT_NE(error_of("", {"rotation_seed=-2"}).find("collision.rotation_seed = -2"), std::string::npos);
  EXPECT_NE(error_of("", {"report.v_frag=-0.1"}).find("report.v_frag = -0.1"), std::string::npos);
  EXPECT_NE(error_of("", {"output.picture_frame=box"}).find("output.picture_frame = \"box\""), std::string::npos);
  EXPECT_EQ(from_string("", {"radius=3e-5", "rotation_seed=4"}).collision.rotation_seed, 4u);
  EXPECT_DOUBLE_EQ(from_string("", {"radius=3e-5"}).collision.cluster_radius, 3e-5);
  EXPECT_DOUBLE_EQ(from_string("", {}).report.v_frag, 0.0);  // the material's measured v_frag
  EXPECT_DOUBLE_EQ(from_string("", {"report.v_frag=0.17"}).report.v_frag, 0.17);  // the reference's unit
  EXPECT_NE(error_of("", {"phi=0.9"}).find("collision.filling_factor = 0.9"), std::string::npos);
  EXPECT_NE(error_of("", {"n=0"}).find("collision.grains = 0"), std::string::npos);
  EXPECT_NE(error_of("", {"threads=-1"}).find("engine.threads = -1"), std::string::npos);
  EXPECT_NE(error_of("", {"n=2.5"}).find("must be an integer"), std::string::npos);
  // Found by fuzz_config: a huge float where an integer belongs must not overflow the cast.
  EXPECT_NE(error_of("", {"seed=5e54"}).find("is outside the integers a key holds"), std::string::npos);
  EXPECT_EQ(from_string("", {"n=2e3"}).collision.grains, 2000u);
  EXPECT_NE(error_of("", {"collision.cluster_a=\"a.grains\""}).find("give both cluster files or neither"),
            std::string::npos);
  EXPECT_NE(error_of("", {"output.snapshot_times=3"}).find("must be an array"), std::string::npos);
}

TEST(Config, UnreadableFileIsAnInputError) {
  EXPECT_THROW(load_config(std::string("no-such-folder/dustsim.toml"), {}), InputError);
}

}  // namespace
}  // namespace dustsim
