#pragma once
// Grain material and contact-model parameters (docs/model.md). All SI. The
// constants derived from them: contact/derived_constants.hpp. Their allowed
// ranges, units and the configuration keys that set them: io/config_keys.cpp.
#include <cmath>
#include <string>
#include <vector>

namespace dustsim {

// Grains of several radii (Material::grain_radius_spread): ln(R / R_g) is
// normal with width sigma, cut at +-kRadiusSpreadCut sigma (redrawn beyond);
// sigma is at most kMaxRadiusSpread, so that the largest grains (2.12 R_g)
// bond within the growth's 5 R_g cells and the smallest (0.47 R_g) keep
// contact times within a factor 2.1 of R_g's.
inline constexpr double kRadiusSpreadCut = 2.5;
inline constexpr double kMaxRadiusSpread = 0.3;

// What a grain is made of. Every field is a named, unit-documented input.
struct Material {
  std::string name = "silica";
  double grain_radius = 0.76e-6;       // R_g [m]; the median radius when the grains differ
  // The width sigma of ln(R / R_g) for grains of several radii: lognormal about
  // R_g, cut at +-kRadiusSpreadCut sigma (generate/grain_radii.hpp); 0: every
  // grain R_g.
  double grain_radius_spread = 0.0;    // sigma [-]
  double density = 2000.0;             // rho [kg/m^3]
  double youngs_modulus = 54e9;        // Y [Pa]
  double poisson_ratio = 0.17;         // nu [-]
  // gamma [J/m^2]: SiO2's surface energy, the value the reference study's runs
  // imply (its measured v_frag, E_break and delta_equ; docs/model.md, "The
  // reference as run"); its text prints 0.05, preset "silica-printed".
  double surface_energy = 0.025;
  double damping_time = 0.5e-9;        // A, viscoelastic normal dissipation [s]
  double rolling_yield_distance = 1e-10;  // xi [m]

  // The radii the spread allows: R_g exp(-+kRadiusSpreadCut sigma) [m].
  double smallest_grain_radius() const { return grain_radius * std::exp(-kRadiusSpreadCut * grain_radius_spread); }
  double largest_grain_radius() const { return grain_radius * std::exp(kRadiusSpreadCut * grain_radius_spread); }

  // G = Y / (2 (1 + nu)) [Pa]
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  // Reduced modulus of two grains of this material, 1/M = 2 (1 - nu^2) / Y [Pa]:
  // the one the reference's restitution fit implies, which also gives its printed
  // delta_equ = 3.0e-10 m at gamma = 0.025 (docs/model.md, "The reference as run").
  double reduced_modulus() const { return youngs_modulus / (2.0 * (1.0 - poisson_ratio * poisson_ratio)); }
};

// The time step of the silica preset, Ringl et al. (2012)'s [s]. Every preset
// carries its own (kPresets in material.cpp; docs/model.md, "Materials").
inline constexpr double kSilicaTimeStep = 50e-12;

// The contact laws `model.contact` selects (docs/model.md): "ringl2012", the
// reference study's (contact_model.hpp), and "jkr-dt", JKR adhesion with
// Dominik & Tielens / Wada et al. springs and contact history
// (jkr_dt_model.hpp).
inline constexpr const char* kRingl2012Law = "ringl2012";
inline constexpr const char* kJkrSpringsLaw = "jkr-dt";

// Numerical parameters of the contact model that are not material properties.
struct ModelSettings {
  std::string contact = kRingl2012Law;   // the contact law
  double time_step = kSilicaTimeStep;    // dt [s]; material.preset sets the preset's
  // The friction regularisation constants are this fraction of (mass or moment of
  // inertia) / dt: eta_t = c * m / dt, eta_r = eta_tw = c * I / dt (docs/model.md, "Terms").
  double friction_regularization = 0.1;  // c [-]
  // Clip the Hertz + damping repulsion at zero so the damping term never pulls
  // (docs/model.md, "Restitution"): clipped, the law gives e = 0.691 at 1 m/s,
  // the 0.69 that Ringl et al. (2012) fitted A to; unclipped, 0.680.
  bool clip_repulsion = true;
  bool adhesion = true;   // constant adhesion force f_adh while in contact
  bool friction = true;   // sliding, rolling and twisting friction
  bool damping = true;    // viscoelastic normal damping (A)
  bool allow_large_time_step = false;  // accept dt beyond the safe fraction of the contact time
};

// Throws InputError (model.contact) unless the law is ringl2012: `what` (a
// command or experiment) does not run the jkr-dt law yet.
void require_ringl2012(const ModelSettings& settings, const std::string& what);

// Silica as the reference study ran it (the default): gamma = 0.025 J/m^2.
inline Material silica() { return Material{}; }

// Silica as the reference study prints it: gamma = 0.05 J/m^2, "twice the
// surface energy" (Ringl et al. 2012, section 2), everything else as silica().
Material silica_printed();

// Which reading of the reference study a material is (docs/model.md, "The
// reference as run"), told from its values, not its name: "as run" for
// silica() (gamma = 0.025), "as printed" for silica_printed() (0.05), "" for
// any other material. Kept results are labelled by this.
std::string reference_reading(const Material& material);

// Water ice: 0.1 um grains with the parameters of Wada et al. (2007, 2009) and a
// damping time that gives silica's restitution law (docs/model.md, "Materials").
Material ice();

// A material preset: what `material.preset` sets. `time_step` resolves the
// preset's contacts as the reference 50 ps resolves silica's (docs/model.md,
// "Materials"); `element` names its grains in snapshots.
struct MaterialPreset {
  const char* name;
  const char* element;
  Material (*make)();
  double time_step;  // [s]
};

// The preset named `name`, or null.
const MaterialPreset* find_material_preset(const std::string& name);
// Returns the named preset's material; throws InputError listing the valid names otherwise.
Material material_preset(const std::string& name);
// The named preset's time step [s]; throws as material_preset does.
double preset_time_step(const std::string& name);
// Every preset's name, in table order (silica first: the defaults).
std::vector<std::string> material_preset_names();

// The chemical symbol that stands for the material's grains in snapshots (the
// extended XYZ species, docs/collision.md, "Snapshots"): the preset table's,
// looked up by the material's name, which only material.preset sets (keys that
// override a preset's values keep its symbol); "X", ASE's dummy element, for a
// name that is no preset's.
const char* element_symbol(const Material& material);

}  // namespace dustsim
