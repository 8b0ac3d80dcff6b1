#pragma once
// What the LAMMPS pair style dustsim/ringl2012 (pair_dustsim_ringl2012.h) takes
// from dustsim, free of LAMMPS: the reference law's material and model settings
// from the words of its pair_style and pair_coeff commands (docs/lammps.md),
// validated as dustsim validates them (InputError naming the key, the value
// and what is allowed).
#include <optional>
#include <string>
#include <vector>

#include "core/material.hpp"

namespace dustsim::lammps {

// pair_style dustsim/ringl2012 [adhesion yes|no] [damping yes|no]
//   [friction yes|no] [clip yes|no] [speed V]
// Each switch given replaces the configuration's model.<key> (clip:
// model.clip_repulsion); speed [m/s] is the relative speed the time step is
// checked at (absent: the largest in the state at the run's start).
struct StyleOptions {
  std::optional<bool> adhesion, damping, friction, clip;
  std::optional<double> speed;
};
StyleOptions parse_style_options(const std::vector<std::string>& words);

// pair_coeff * * SOURCE [key=value ...]
// SOURCE: a material preset (silica, silica-printed, ice) or a dustsim
// configuration file (*.toml, e.g. the config.toml that `dustsim
// export-lammps` writes); each key=value then overrides a material.* or
// model.* key, in the syntax of `dustsim --set`. Keys of other tables are
// refused: LAMMPS's own commands set the box, the state and the run.
struct LawSettings {
  Material material;
  ModelSettings model;
};
LawSettings parse_coeff(const std::string& source, const std::vector<std::string>& overrides);

// The model a run evaluates: the law's, with the style's switches, for
// LAMMPS's time step dt [s] (the integrator's, which the friction
// regularisation eta = c m / dt is derived for: docs/model.md, "Terms").
// Throws InputError (model.time_step) for a dt above a twentieth of
// the Hertz contact time at `speed` [m/s] of two grains of the atoms'
// smallest radius [m] and smallest density [kg/m^3] (io/config.hpp,
// check_time_step): the law's terms take each pair's radii and masses from
// the atoms, so only this check reads a grain radius and density.
ModelSettings model_for_run(const LawSettings& law, const StyleOptions& style, double dt, double speed,
                            double smallest_radius, double smallest_density);

}  // namespace dustsim::lammps
