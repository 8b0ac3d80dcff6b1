#include "core/material.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace dustsim {

// Water ice, 0.1 um grains (docs/model.md, "Materials", gives each source):
// R_g, rho, Y, nu, gamma and xi are the values of Wada et al. (2007, ApJ 661,
// 320; 2009, ApJ 702, 1490) for icy monomers. gamma = 0.1 J/m^2 enters as the
// model's gamma, f_adh = 4 pi R_red gamma; xi = 8 A is their critical rolling
// displacement, which enters D_r = 2 f_adh xi as it enters their 2 F_c xi.
// A keeps silica's restitution law: e(v) depends on A only through A / t_c(v),
// t_c the Hertz contact time (docs/model.md), so
//   A_ice = A_silica t_c,ice(1 m/s) / t_c,silica(1 m/s) = 0.5 ns x 1.0409 / 4.6754 = 0.1113 ns,
// and e = 0.69 at 1 m/s, as for silica.
Material ice() {
  Material m;
  m.name = "ice";
  m.grain_radius = 0.1e-6;            // R_g [m]
  m.density = 1000.0;                 // rho [kg/m^3]
  m.youngs_modulus = 7e9;             // Y [Pa]
  m.poisson_ratio = 0.25;             // nu [-]
  m.surface_energy = 0.1;             // gamma [J/m^2]
  m.damping_time = 0.1113e-9;         // A [s]
  m.rolling_yield_distance = 8e-10;   // xi [m]
  return m;
}

Material silica_printed() {
  Material m;
  m.name = "silica-printed";
  m.surface_energy = 0.05;  // gamma [J/m^2], as Ringl et al. (2012) print it
  return m;
}

namespace {

// Every value but the name and gamma equal: a and b are one silica reading
// apart at most.
bool same_but_adhesion(const Material& a, const Material& b) {
  return a.grain_radius == b.grain_radius && a.grain_radius_spread == b.grain_radius_spread &&
         a.density == b.density && a.youngs_modulus == b.youngs_modulus && a.poisson_ratio == b.poisson_ratio &&
         a.damping_time == b.damping_time && a.rolling_yield_distance == b.rolling_yield_distance;
}

}  // namespace

std::string reference_reading(const Material& material) {
  const Material run = silica(), printed = silica_printed();
  if (!same_but_adhesion(material, run)) return "";
  if (material.surface_energy == run.surface_energy) return "as run";
  if (material.surface_energy == printed.surface_energy) return "as printed";
  return "";
}

namespace {

// The presets, each with the element symbol its grains get in snapshots (a
// compound's heaviest element: silica SiO2 Si, water ice H2O O) and its time
// step. Ice's 5 ps: the dimer break-up speed v_frag then lies 0.10 % above its
// dt -> 0 limit, as silica's does at 50 ps (0.08 %; silica-printed 0.10 %), and
// a 1 m/s contact takes 208 steps (silica: 93), an oscillation about delta_equ
// 227 (silica: 221, silica-printed 197).
constexpr MaterialPreset kPresets[] = {
    {"silica", "Si", silica, kSilicaTimeStep},
    {"silica-printed", "Si", silica_printed, kSilicaTimeStep},
    {"ice", "O", ice, 5e-12},
};

const MaterialPreset& preset_or_throw(const std::string& name) {
  if (const MaterialPreset* p = find_material_preset(name)) return *p;
  throw InputError("material.preset", "\"" + name + "\"",
                   fmt::format("unknown preset; valid presets: {}", fmt::join(material_preset_names(), ", ")));
}

}  // namespace

void require_ringl2012(const ModelSettings& settings, const std::string& what) {
  if (settings.contact == kRingl2012Law) return;
  throw InputError("model.contact", "\"" + settings.contact + "\"",
                   what + " runs the \"ringl2012\" law only so far (docs/model.md, \"The jkr-dt law\", says where "
                          "the \"jkr-dt\" law runs)");
}

const MaterialPreset* find_material_preset(const std::string& name) {
  for (const MaterialPreset& p : kPresets)
    if (name == p.name) return &p;
  return nullptr;
}

std::vector<std::string> material_preset_names() {
  std::vector<std::string> names;
  for (const MaterialPreset& p : kPresets) names.emplace_back(p.name);
  return names;
}

Material material_preset(const std::string& name) { return preset_or_throw(name).make(); }

double preset_time_step(const std::string& name) { return preset_or_throw(name).time_step; }

const char* element_symbol(const Material& material) {
  const MaterialPreset* p = find_material_preset(material.name);
  return p ? p->element : "X";
}

}  // namespace dustsim
