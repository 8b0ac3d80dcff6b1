#pragma once
// One collision from configuration to results: set-up, run with time series and
// snapshots, final analysis, and every output file in one run folder.
//
// Files in the run folder (all written atomically):
//   results.json            configuration, seeds, code version, clusters, outcome, timing
//   timeseries.csv          one row every output.thermo_every steps
//   initial.grains, final.grains   states (the grain file format, readable by `analyze`)
//   snapshot-<step>.dump / .xyz    LAMMPS dump and extended XYZ at snapshot times and the end
//   initial.png, final.png  grains coloured by original cluster
//   final-filling.png       cut-away of the final state coloured by local filling factor
//   snapshot-<step>.png     grains by original cluster at each snapshot time
//   config.toml             the resolved configuration (what --resume reads)
//   checkpoint.bin          the last checkpoint (every output.checkpoint_every
//                           steps or checkpoint_minutes, and on SIGINT/SIGTERM)
#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/fragments.hpp"
#include "experiments/collision_run.hpp"
#include "io/config.hpp"

namespace dustsim {

struct JobOptions {
  std::string out_dir;
  bool resume = false;  // continue from out_dir/checkpoint.bin with out_dir/config.toml
  // Called at every time-series row with the row and the total step count.
  std::function<void(const ThermoRow&, std::uint64_t total_steps)> progress = {};
  // Polled with the interrupt signal (at least every kPollSteps steps, on the
  // calling thread): true stops the run as SIGINT does (checkpoint, Interrupted).
  // For callers that keep their own signal handling (the Python module).
  std::function<bool()> stop_requested = {};
  // A new run in a folder that holds another run's files removes them first
  // (else it is refused: run_folder.hpp).
  bool overwrite = false;
  // Called with a warning the caller should show (a resumed checkpoint that
  // predates trajectory records); the warnings are in results.json too.
  std::function<void(const std::string&)> warn = {};
};

// Runs the collision and returns the results JSON (also written to results.json).
// A resumed run gives the same final state and outcome, bit for bit, as one
// that was never stopped (same thread count). Throws Interrupted after writing
// a checkpoint when SIGINT/SIGTERM arrive (if install_interrupt_handlers() was
// called), SimulationError when a health check fails (the last good checkpoint
// is kept).
nlohmann::json run_collision_job(const Config& config, const JobOptions& options);

// The steps collision.duration holds: duration / dt, rounded.
std::uint64_t run_steps(const Config& config);

// The configuration a run folder was started with (its config.toml), with
// `overrides` (key=value, as --set) laid over it: only keys that do not
// determine the trajectory (run_identity.hpp: collision.duration,
// engine.threads, output.*) may change; any other that changes is an
// InputError naming it and saying that `what` (e.g. "a resumed run") may not.
Config run_folder_config(const std::string& run_dir, const std::vector<std::string>& overrides,
                         const std::string& what);
// The same for --resume, which needs the folder's config.toml and checkpoint.bin
// (an InputError naming --resume for either missing).
Config load_run_config(const std::string& run_dir, const std::vector<std::string>& overrides = {});

// Why the checkpoint in `run_dir` cannot continue a run of `config`: the
// trajectory keys that differ, another law/format version, another initial
// state than the folder's initial.grains; "" if it can. Old checkpoints
// without a trajectory record pass (`warning` says so). Throws InputError for
// an unreadable checkpoint.
std::string resume_conflict(const std::string& run_dir, const Config& config, std::string* warning = nullptr);

// The analysis of a state with its contacts (state_contacts): outcome JSON,
// plus pictures and dumps into out_dir if not empty (the material gives the
// snapshots' element symbol).
nlohmann::json analyze_state(const Particles& particles, const Box& box, const ContactList& contacts,
                             std::uint64_t step, double time, const std::string& out_dir, const OutputSpec& output,
                             const Material& material);

}  // namespace dustsim
