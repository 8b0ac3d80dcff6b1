// Configuration: strict keys, types, ranges, overrides.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/config.hpp"

namespace dustsim {
namespace {

Config from_string(const std::string& text, std::vector<std::string> overrides = {}) {
  toml::table t = toml::parse(text);
  merge_into(t, parse_overrides(overrides));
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

TEST(Config, FileValuesAndOverrides) {
  const Config c = from_string("[material]\ndensity = 2100\nsurface_energy = 0.1\n",
                               {"material.density=2200", "dt=2.5e-11", "model.friction=false"});
  EXPECT_DOUBLE_EQ(c.material.density, 2200);
  EXPECT_DOUBLE_EQ(c.material.surface_energy, 0.1);
  EXPECT_DOUBLE_EQ(c.model.time_step, 2.5e-11);
  EXPECT_DOUBLE_EQ(c.engine.time_step, 2.5e-11);
  EXPECT_FALSE(c.model.friction);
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
  EXPECT_NE(error_of("", {"material.preset=basalt"}).find("valid presets: silica"), std::string::npos);
  EXPECT_NE(error_of("", {"nonsense"}).find("expected key=value"), std::string::npos);
  EXPECT_NE(error_of("", {"material.density=[1,"}).find("not a valid TOML value"), std::string::npos);
  EXPECT_NE(error_of("material = 3\n").find("must be a table"), std::string::npos);
}

TEST(Config, UnreadableFileIsAnInputError) {
  EXPECT_THROW(load_config(std::string("no-such-folder/dustsim.toml"), {}), InputError);
}

}  // namespace
}  // namespace dustsim
