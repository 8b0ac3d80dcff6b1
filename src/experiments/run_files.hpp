#pragma once
// What a collision's run folder holds besides results.json (docs/collision.md,
// "Run folder"): the logs' rows, snapshots, the checkpoint with the state a
// resumed run needs, the grains that left an open box.
#include <cstdint>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/outcome.hpp"
#include "engine/simulation.hpp"
#include "experiments/collision_run.hpp"
#include "experiments/settle_tracker.hpp"
#include "analysis/fragments.hpp"
#include "io/config.hpp"
#include "io/grain_file.hpp"

namespace dustsim {

std::string path_in(const std::string& dir, const std::string& name);

// The metadata of a state's grain file, the run's contact law ("contact_law") among it.
nlohmann::json state_metadata(const Simulation& sim, const Material& mat);
// The same with, under the jkr-dt law, its formed contacts as pairs of grain
// ids ("contacts"): a JKR contact
// holds at negative overlap, so the overlaps alone do not tell them
// (initial.grains, final.grains; `dustsim analyze` reads them back with
// state_contacts).
nlohmann::json state_file_metadata(const Simulation& sim, const Material& mat);

// The contacts of a grain file's state as grain index pairs: its "contacts"
// (ids) where it has them, else the overlapping pairs (the reference law's
// contacts). Throws InputError naming the file for a jkr-dt state without
// "contacts" or with ids it does not hold.
ContactList state_contacts(const GrainFile& file, const Box& box, const std::string& path);

// timeseries.csv's header; with the energy lost by mechanism (ThermoRow::lost)
// six more columns, lost_damping ... lost_breaking [J].
std::string time_series_header(bool by_mechanism);
extern const char* const kSettleHeader;      // settle.csv
std::string thermo_csv(const ThermoRow& r);
std::string settle_csv(const SettleSample& s);

// The grains a picture of this state is fitted to (output.picture_frame).
std::vector<unsigned char> picture_frame(const OutputSpec& output, const CollisionOutcome& outcome);

// snapshot-<step>.dump, .xyz and .png, as output asks; the XYZ's species is
// the material's element symbol.
void write_snapshot_files(const std::string& dir, const std::string& stem, const Particles& p, const Box& box,
                          std::uint64_t step, double time, const OutputSpec& output, const Material& material,
                          const CollisionOutcome& outcome);

// trajectory.dump: every snapshot-<step>.dump of the run folder, in step
// order, as one multi-frame LAMMPS dump (OVITO and ASE read it as a
// trajectory; `dustsim analyze --frame K` reads one frame). Written at the
// end of a run that took snapshots at output.snapshot_times, from the
// files themselves, so a resumed run's frames are each in it once.
void write_trajectory_dump(const std::string& dir);

// What a run needs besides the grains to go on after a restart.
struct RunContext {
  double initial_energy = 0.0;
  double initial_kinetic = 0.0;
  nlohmann::json setup;  // clusters, radius, offset, seeds: copied into the results
  SettleState settle;    // the settle test's history
  nlohmann::json at_settle = nullptr;  // the outcome when it settled, for runs that go on
  std::vector<EscapedFragment> escaped;  // fragments taken out at an open boundary, in order
  // The total energy (kinetic and internal contact) those fragments carried
  // out of the run when they left [J]: not dissipated, only gone.
  double escaped_energy = 0.0;
  // Wall-clock seconds of the earlier attempts up to the checkpoint this run
  // continues from (0 for a new run; none if that checkpoint did not record
  // them), and when this attempt started: a checkpoint records their sum, so
  // that a run continued over several attempts can state its whole cost.
  std::optional<double> wall_before = 0.0;
  std::chrono::steady_clock::time_point attempt_start = std::chrono::steady_clock::now();
  // What determines the trajectory (run_identity.hpp), carried by every checkpoint.
  nlohmann::json trajectory = nullptr;
  // Whether grains of the two clusters have touched (a contact between them at
  // a poll, every kPollSteps steps at most): a run in which they never did has
  // the outcome "no contact". Checkpoints that predate it count as touched.
  bool touched = false;

  // The seconds of every attempt so far, or none if an earlier one's are unknown.
  std::optional<double> wall_seconds() const {
    if (!wall_before) return std::nullopt;
    return *wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - attempt_start).count();
  }
};

// The row with its dissipated energy less what escaped fragments carried away.
ThermoRow without_escaped(ThermoRow row, const RunContext& ctx);

// The grains of every escaped fragment, at the step each left (escaped.grains).
// On resume, those still in the run (`in_run`: the resumed state's grains;
// they escaped after its checkpoint, and will again) are dropped.
class EscapedGrains {
 public:
  EscapedGrains(const std::string& path, bool resume, const Particles& in_run);
  // Adds grain i of `p` (its state now).
  void add(const Particles& p, std::size_t i);
  void write(const nlohmann::json& metadata) const;

 private:
  std::string path_;
  Particles grains_;
};

// checkpoint.bin: the state, its last neighbour build and the run context.
void save_checkpoint(const std::string& dir, const Simulation& sim, const Material& mat, const RunContext& ctx);
// The run context a checkpoint carries.
RunContext context_of(const nlohmann::json& checkpoint_metadata);

}  // namespace dustsim
