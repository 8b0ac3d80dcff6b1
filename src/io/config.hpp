#pragma once
// The run configuration: embedded defaults, then a TOML file, then --set
// overrides, read strictly (unknown keys and wrong types are errors) and
// validated once. Every key: io/config_keys.hpp, docs/config.md.
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include <nlohmann/json.hpp>

#include "core/collision_spec.hpp"
#include "core/material.hpp"
#include "engine/simulation_settings.hpp"

namespace dustsim {

// What a collision run writes, and how often.
struct OutputSpec {
  long long thermo_every = 1000;       // steps between time-series rows (and progress updates)
  std::vector<double> snapshot_times;  // simulated times [s] of extra snapshots (dump, xyz, PNG)
  long long image_size = 800;          // PNG width and height [pixels]
  bool pictures = true;                // PNG pictures of snapshots and the final state
  // What the pictures of a state are fitted to: "fragments" (the largest
  // fragment and every fragment at least a tenth its size) or "all" (every grain).
  std::string picture_frame = "fragments";
  bool dumps = true;                   // LAMMPS dump and extended XYZ of snapshots and the final state
  long long checkpoint_every = 100000; // steps between checkpoints (0: only by time and at signals)
  double checkpoint_minutes = 10.0;    // wall-clock minutes between checkpoints (0: only by steps)
};

// When a collision ends (docs/collision.md, "Settled outcomes"): at
// collision.duration, or as soon as its outcome can no longer change.
struct RunSpec {
  bool stop_when_settled = true;        // end at the settle time (false: run to t_end, record it)
  // [s] the census and contacts must hold this long; 0: kDefaultSettleWindow,
  // and a run shorter than that runs to its end, marked unsettled.
  double settle_window = 0.0;
  double settle_contact_change = 0.005; // largest relative change of the contacts over the window
  double settle_internal_energy = 0.3;  // fraction of min(E_roll, E_break) a fragment's internal motion may hold per grain
  // Runs above kMaxRunSteps steps or kMaxRunGrainSteps grain-steps are refused
  // unless this is set (check_run_cost): such a run is almost always a typo in
  // the time step, the duration or the grain count.
  bool allow_long_run = false;
};

// How a study's report presents its results.
struct ReportSpec {
  // The velocity unit of every v / v_frag axis and table [m/s]; 0, the
  // default: the relative dimer break-up speed measured for the study's
  // material (0.1717 m/s for silica, the reference's v_frag = 0.17 m/s, which
  // is printed beside it: Ringl et al. 2012, 5 m/s = 29 v_frag).
  double v_frag = 0.0;
};

// The reference study's velocity unit, v_frag = 0.17 m/s (Ringl et al. 2012,
// section 2), printed beside a report's measured unit.
inline constexpr double kReferenceVfrag = 0.17;

struct Config {
  Material material;
  ModelSettings model;
  SimulationSettings engine{0.2e-6, 0};  // collisions use all cores unless told
  CollisionSpec collision;
  OutputSpec output;
  RunSpec run;
  ReportSpec report;
};

// The whole configuration as JSON (recorded in every result file).
nlohmann::json to_json(const Config& c);
// The same as TOML text, readable back by load_config (a run folder's config.toml).
std::string to_toml_text(const Config& c);

// Largest time step accepted without model.allow_large_time_step: a twentieth
// of the elastic Hertz contact time at the collision speed (at least 1 m/s).
double max_safe_time_step(const Material& material, double speed);
// Throws InputError (model.time_step) if dt exceeds it at this relative speed,
// unless model.allow_large_time_step: collisions, `pair`, `vfrag`.
void check_time_step(const Material& material, const ModelSettings& model, double speed);
// Throws InputError (collision.duration) for a run of zero steps (a duration
// below half a time step), and check_run_cost for the grains the config grows
// (runs from cluster files are checked once the files are read).
void check_run_length(const Config& c);

// The costs refused without run.allow_long_run: 1e9 steps (1e-4 s at 1e-13 s),
// and 1e13 grain-steps, ten times the size study's 2 x 250,000 grains over 2e6
// steps, about 3 days of this project's reference machine at 4e7 grain-steps/s.
inline constexpr double kMaxRunSteps = 1e9;
inline constexpr double kMaxRunGrainSteps = 1e13;
// Throws InputError naming the estimate (steps, grain-steps, and the hours at
// 4e7 grain-steps/s) for a collision of `grains` grains in all above either
// limit, unless run.allow_long_run.
void check_run_cost(const Config& c, double grains);
// The settle window where run.settle_window is 0, the default [s].
inline constexpr double kDefaultSettleWindow = 1e-5;
// The window a run's settle test uses: run.settle_window, or kDefaultSettleWindow where it is 0.
double settle_window(const RunSpec& run);
// Throws InputError (run.settle_window) for a window shorter than ten contact
// times, or for a window given (non-zero) longer than the run while
// run.stop_when_settled is on. The default window longer than a short run
// is no error: that run goes to its end and its verdict is marked unsettled.
void check_settle_window(const Config& c);

// Positions are doubles in [0, box]: near x they are resolved to x 2^-52
// (kPositionEpsilon), and so are the overlaps, their differences. The box
// must keep that below kOverlapResolution of the equilibrium overlap
// delta_equ: box <= kOverlapResolution delta_equ / 2^-52, 136 m for silica
// (delta_equ = 3.01e-10 m), 663 m for ice. Larger boxes change the forces
// with the rounding (at 1e6 m, 2.2e-10 m: most of delta_equ).
inline constexpr double kPositionEpsilon = 0x1p-52;
inline constexpr double kOverlapResolution = 1e-4;
// The largest box side whose positions resolve kOverlapResolution delta_equ [m].
double max_resolved_box(const Material& material);
// Throws InputError (collision.box) for a box above max_resolved_box.
void check_box_resolution(const Config& c);

// Throws InputError (output.snapshot_times) for a snapshot time after the run's end.
void check_snapshot_times(const Config& c);

// Parses `key=value` overrides into a TOML table (values in TOML syntax; a bare
// word is taken as a string). Short aliases (e.g. `dt`) map to their full keys.
toml::table parse_overrides(const std::vector<std::string>& overrides);

// Merges `top` into `base`, recursively; values in `top` win.
void merge_into(toml::table& base, const toml::table& top);

// Lays a higher layer of keys over a lower one (--set over a file, a study
// job's keys over its study's): merge_into, except that a material.preset in
// `top` first takes out of `base` every key a preset sets (set_by_preset,
// config_keys.hpp), so that the preset replaces them; keys beside it in `top`
// override it as they do within one layer.
void merge_layer(toml::table& base, const toml::table& top);

// Reads a configuration table strictly and validates it. Throws InputError.
// Every key, its type, unit and range: io/config_keys.hpp (docs/config.md).
Config read_config(const toml::table& table);

// The keys only: types and ranges, not the rules between keys (a study's shared
// settings, which its jobs' overrides complete).
Config read_config_keys(const toml::table& table);

// Every key's range (config_keys.hpp) and the rules between keys (both cluster
// files or neither; a time step that resolves the contacts); throws InputError.
void check_config(const Config& c);

// defaults <- file (if given) <- overrides (merge_layer: a preset among the
// overrides replaces the file's material and time step); throws InputError on
// any problem, including a file that cannot be read or parsed.
Config load_config(const std::optional<std::string>& file, const std::vector<std::string>& overrides);

// Reads a TOML file; throws InputError naming the file and the parse error.
toml::table read_toml_file(const std::string& path);

}  // namespace dustsim
