// Derived constants of the silica preset against the values docs/model.md and
// Ringl et al. (2012) quote; the ice preset's values and derived constants
// against their closed forms (docs/model.md, "Materials").
#include <gtest/gtest.h>

#include <cmath>

#include "contact/derived_constants.hpp"
#include "contact/adhesion.hpp"
#include "contact/normal_hertz.hpp"
#include "core/error.hpp"
#include "core/material.hpp"
#include "io/config.hpp"
#include "io/config_keys.hpp"

namespace dustsim {
namespace {

// Relative tolerance 0.2 %: the values are quoted to four significant figures.
void expect_rel(double value, double expected, double rel = 2e-3) {
  EXPECT_NEAR(value, expected, std::abs(expected) * rel) << "expected " << expected;
}

// The default silica, the reference study as run (gamma = 0.025 J/m^2):
// delta_equ is its printed 3.0e-10 m (eq. 11) and v_sound its printed
// 19.86 m/s (eq. 10 with 6 gamma, n_c = 2 x 7475).
TEST(Material, SilicaDerivedConstantsMatchTheQuotedValues) {
  const DerivedConstants d = derive(silica());
  expect_rel(d.grain_mass, 3.678e-15);
  expect_rel(d.moment_of_inertia, 0.4 * 3.678e-15 * 0.76e-6 * 0.76e-6);
  expect_rel(d.reduced_radius, 0.38e-6);
  expect_rel(d.reduced_modulus, 27.80e9);
  expect_rel(d.shear_modulus, 23.08e9);
  expect_rel(d.adhesion_force, 1.194e-7);
  expect_rel(d.equilibrium_overlap, 3.011e-10, 2e-3);
  EXPECT_NEAR(d.equilibrium_overlap, 3.0e-10, 0.1e-10);  // the reference's printed value, to its digits
  expect_rel(d.rolling_energy, 5.626e-17);
  expect_rel(d.rolling_torque_cap, 2 * 1.194e-7 * 1e-10);
  expect_rel(sound_speed(silica(), kReferenceContacts), 19.86);
}

// The reference as printed (gamma = 0.05 J/m^2): its E_roll = 1.125e-16 J
// (eq. 14) is this reading's; delta_equ and v_sound are not its printed ones.
TEST(Material, SilicaPrintedDerivedConstantsMatchTheQuotedValues) {
  const Material m = silica_printed();
  const DerivedConstants d = derive(m);
  EXPECT_EQ(m.surface_energy, 0.05);
  expect_rel(d.adhesion_force, 2.388e-7);
  expect_rel(d.equilibrium_overlap, 4.78e-10, 2e-3);
  expect_rel(d.rolling_energy, 1.125e-16);
  expect_rel(d.rolling_torque_cap, 2 * 2.388e-7 * 1e-10);
  expect_rel(sound_speed(m, kReferenceContacts), 28.08);
  EXPECT_EQ(preset_time_step("silica-printed"), preset_time_step("silica"));
}

// Runs are labelled by their material's values, not its name.
TEST(Material, ReferenceReadingFollowsTheValues) {
  EXPECT_EQ(reference_reading(silica()), "as run");
  EXPECT_EQ(reference_reading(silica_printed()), "as printed");
  Material renamed = silica_printed();
  renamed.name = "silica";  // a kept run of the old default: gamma 0.05 under the name silica
  EXPECT_EQ(reference_reading(renamed), "as printed");
  Material other = silica();
  other.surface_energy = 0.03;
  EXPECT_EQ(reference_reading(other), "");
  Material stiffer = silica();
  stiffer.youngs_modulus = 108e9;
  EXPECT_EQ(reference_reading(stiffer), "");
  EXPECT_EQ(reference_reading(ice()), "");
}

TEST(Material, EquilibriumOverlapBalancesAdhesion) {
  // At rest (d(delta)/dt = 0), Hertz repulsion equals f_adh at delta_equ: closed form
  // delta_equ^3 = 9 pi^2 gamma^2 R_red / M^2.
  const Material m = silica();
  const DerivedConstants d = derive(m);
  ContactGeometry g{};
  g.overlap = d.equilibrium_overlap;
  g.reduced_radius = d.reduced_radius;
  g.contact_radius = contact_radius(g.overlap, g.reduced_radius);
  const double rep = normal_hertz::force(g, normal_hertz::params(m, ModelSettings{}));
  const double adh = adhesion::force(d.reduced_radius, adhesion::params(m));
  EXPECT_NEAR(rep / adh, 1.0, 1e-12);
}

TEST(Material, PlasticityOnsetFollowsThorntonNing) {
  // v_plast = 3.19 sqrt(2^5 J^5 R^3 / (M^4 m)) scales as J^(5/2).
  const DerivedConstants d = derive(silica());
  EXPECT_NEAR(d.v_plast[1] / d.v_plast[0], std::pow(9.0 / 6.0, 2.5), 1e-12);
  const double direct = 3.19 * std::sqrt(32 * std::pow(6e9, 5) * std::pow(0.38e-6, 3) /
                                         (std::pow(d.reduced_modulus, 4) * d.grain_mass));
  expect_rel(d.v_plast[0], direct, 1e-12);
}

TEST(Material, HertzContactTimeScalesAsSpeedToMinusOneFifth) {
  const Material m = silica();
  EXPECT_NEAR(hertz_contact_time(m, 10.0) / hertz_contact_time(m, 1.0), std::pow(10.0, -0.2), 1e-12);
}

TEST(Material, SoundSpeedUsesContactNumber) {
  const Material m = silica();
  EXPECT_NEAR(sound_speed(m, 4.0), 0.5 * derive(m).sound_speed_factor, 1e-12);
}

// Snapshots name the grains by the preset's element; a name that is no
// preset's gets ASE's dummy element.
TEST(Material, ElementSymbolFollowsThePreset) {
  EXPECT_STREQ(element_symbol(material_preset("silica")), "Si");
  Material custom = silica();
  custom.name = "custom";
  EXPECT_STREQ(element_symbol(custom), "X");
}

TEST(Material, IcePresetHasThePublishedValues) {
  // Wada et al. (2007, 2009): R = 0.1 um, rho = 1000 kg/m^3, Y = 7 GPa, nu = 0.25,
  // gamma = 0.1 J/m^2, xi = 8 A; A from silica's restitution law (below).
  const Material m = material_preset("ice");
  EXPECT_EQ(m.name, "ice");
  EXPECT_DOUBLE_EQ(m.grain_radius, 0.1e-6);
  EXPECT_DOUBLE_EQ(m.density, 1000.0);
  EXPECT_DOUBLE_EQ(m.youngs_modulus, 7e9);
  EXPECT_DOUBLE_EQ(m.poisson_ratio, 0.25);
  EXPECT_DOUBLE_EQ(m.surface_energy, 0.1);
  EXPECT_DOUBLE_EQ(m.rolling_yield_distance, 8e-10);
  EXPECT_DOUBLE_EQ(m.damping_time, 0.1113e-9);
  EXPECT_DOUBLE_EQ(preset_time_step("ice"), 5e-12);
  EXPECT_NO_THROW(check_key_limits(m, ModelSettings{}));
}

TEST(Material, IceDerivedConstantsMatchClosedForms) {
  // Closed forms of docs/model.md ("Derived constants") for R = 1e-7 m, evaluated
  // independently to six figures; relative tolerance 1e-5.
  const DerivedConstants d = derive(ice());
  const double rel = 1e-5;
  expect_rel(d.grain_mass, 4.18879e-18, rel);           // 4/3 pi R^3 rho
  expect_rel(d.reduced_radius, 5e-8, rel);              // R/2
  expect_rel(d.reduced_modulus, 3.73333e9, rel);        // 7e9 / (2 (1 - 0.0625))
  expect_rel(d.shear_modulus, 2.8e9, rel);              // 7e9 / (2 x 1.25)
  expect_rel(d.adhesion_force, 6.28319e-8, rel);        // 4 pi R_red gamma
  expect_rel(d.equilibrium_overlap, 1.47154e-9, rel);   // (9 pi^2 gamma^2 R_red / M^2)^(1/3)
  expect_rel(d.rolling_torque_cap, 1.00531e-16, rel);   // 2 f_adh xi
  expect_rel(d.rolling_energy, 2.36871e-16, rel);       // 6 pi^2 xi gamma R_red
  expect_rel(d.hertz_contact_time_1ms, 1.04088e-9, rel);  // 2.9432 (5 m v^2 / (8 k))^(2/5) / v
  expect_rel(d.oscillation_period, 1.13621e-9, rel);    // 2 pi sqrt((m/2) / (2 M sqrt(R_red delta_equ)))
  expect_rel(d.sound_speed_factor, 153.779, rel);       // (2R - delta_equ) sqrt(6 gamma / (R^3 rho))
}

TEST(Material, IceDampingTimeKeepsSilicasRestitutionLaw) {
  // e(v) depends on A only through A / t_c(v), and t_c(v) / t_c(1 m/s) = v^(-1/5)
  // for every material: equal A / t_c(1 m/s) gives silica's e(v) at every v.
  // A_ice is quoted to four figures (0.1113 ns for 0.11131 ns): within 2e-4.
  const double silica_ratio = silica().damping_time / hertz_contact_time(silica(), 1.0);
  const double ice_ratio = ice().damping_time / hertz_contact_time(ice(), 1.0);
  EXPECT_NEAR(ice_ratio / silica_ratio, 1.0, 2e-4);
}

TEST(Material, EachPresetsTimeStepResolvesItsContacts) {
  // The rule of io/config.hpp (dt <= t_c(v)/20) up to 100 m/s, and at least the
  // reference's resolution of silica: 93.5 steps per 1 m/s contact, 196.8 per
  // oscillation about delta_equ (ice: 208.2 and 227.2).
  EXPECT_DOUBLE_EQ(ModelSettings{}.time_step, preset_time_step("silica"));
  for (const std::string& name : material_preset_names()) {
    const Material m = material_preset(name);
    const double dt = preset_time_step(name);
    const DerivedConstants d = derive(m);
    EXPECT_LE(dt, max_safe_time_step(m, 100.0)) << name;
    EXPECT_GE(d.hertz_contact_time_1ms / dt, 93.0) << name;
    EXPECT_GE(d.oscillation_period / dt, 196.0) << name;
  }
}

TEST(Material, PresetTableListsSilicaFirst) {
  const std::vector<std::string> names = material_preset_names();
  ASSERT_EQ(names.size(), 3u);
  EXPECT_EQ(names[0], "silica");  // the defaults
  EXPECT_EQ(names[1], "silica-printed");
  EXPECT_EQ(names[2], "ice");
  EXPECT_STREQ(element_symbol(material_preset("silica-printed")), "Si");
  EXPECT_EQ(find_material_preset("basalt"), nullptr);
  EXPECT_STREQ(element_symbol(material_preset("ice")), "O");
}

TEST(Material, UnknownPresetListsTheValidOnes) {
  try {
    material_preset("basalt");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "material.preset");
    EXPECT_NE(std::string(e.what()).find("valid presets: silica, silica-printed, ice"), std::string::npos) << e.what();
  }
  EXPECT_THROW(preset_time_step("basalt"), InputError);
}

TEST(Material, ValidationNamesTheKey) {
  Material m = silica();
  m.poisson_ratio = 0.7;
  try {
    check_key_limits(m, ModelSettings{});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "material.poisson_ratio");
    EXPECT_EQ(e.value(), "0.7");
    EXPECT_NE(std::string(e.what()).find("[0, 0.5)"), std::string::npos);
  }
  m = silica();
  m.grain_radius = -1;
  EXPECT_THROW(check_key_limits(m, ModelSettings{}), InputError);
  m = silica();
  m.density = NAN;
  EXPECT_THROW(check_key_limits(m, ModelSettings{}), InputError);
  EXPECT_THROW(material_preset("basalt"), InputError);
}

}  // namespace
}  // namespace dustsim
