#include "experiments/collision_job.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "contact/derived_constants.hpp"
#include "analysis/outcome.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"
#include "experiments/job_observer.hpp"
#include "experiments/run_files.hpp"
#include "experiments/run_folder.hpp"
#include "experiments/run_identity.hpp"
#include "experiments/settle_tracker.hpp"
#include "experiments/two_grain.hpp"
#include "generate/collision_setup.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/grain_file.hpp"
#include "io/json_report.hpp"
#include "io/pictures.hpp"
#include "experiments/history_json.hpp"

namespace dustsim {

namespace {

using Clock = std::chrono::steady_clock;

nlohmann::json setup_json(const CollisionSetup& setup, const CollisionSpec& spec) {
  nlohmann::json clusters = nlohmann::json::array();
  for (const ClusterInfo& c : setup.clusters) {
    nlohmann::json j = to_json(c.structure);
    j["source"] = c.source;
    j["max_probe_count"] = c.max_probe_count;
    j["cluster_radius"] = c.cluster_radius;
    clusters.push_back(j);
  }
  return {{"clusters", clusters},
          {"cluster_radius", setup.cluster_radius},
          {"impact_offset", setup.impact_offset},
          {"box",
           {{"side", setup.box.side},
            {"requested", spec.box},
            {"room_needed", setup.room_needed},
            {"enlarged", setup.box.side != spec.box}}},
          {"seeds",
           {{"master", spec.seed}, {"cluster_a", setup.seeds.cluster_a}, {"cluster_b", setup.seeds.cluster_b},
            {"rotation", setup.seeds.rotation}}}};
}

// The granular sound speed (docs/model.md, eq. 10 of Ringl et al. 2012) with
// n_c the two clusters' own contacts, and with the reference's 2 x 7475.
nlohmann::json sound_speed_json(const Material& material, const nlohmann::json& clusters) {
  double contacts = 0;
  for (const auto& c : clusters) contacts += c["contacts"].get<double>();
  return {{"contacts", contacts},
          {"value", contacts > 2 ? nlohmann::json(sound_speed(material, contacts)) : nlohmann::json(nullptr)},
          {"reference_contacts", kReferenceContacts},
          {"reference_value", sound_speed(material, kReferenceContacts)}};
}

// The settle test's settings for this run: the thresholds of config.run, the
// contact law's cheapest irreversible event min(E_roll, E_break), a margin of
// two grain radii, and whether the box has periodic images.
SettleSettings settle_settings(const Config& config) {
  SettleSettings s;
  s.stop = config.run.stop_when_settled;
  s.window = settle_window(config.run);
  s.contact_change = config.run.settle_contact_change;
  s.internal_energy = config.run.settle_internal_energy;
  const FragmentationVelocity vfrag =
      find_fragmentation_velocity(config.material, config.model, 1e-4, config.run.allow_long_run);
  s.event_energy = std::min(derive(config.material).rolling_energy, vfrag.break_energy);
  s.margin = 2.0 * config.material.grain_radius;
  s.periodic = config.collision.boundary == "periodic";
  return s;
}

RunSchedule make_schedule(const Config& config, double initial_energy) {
  RunSchedule schedule;
  schedule.total_steps = run_steps(config);
  schedule.thermo_every = static_cast<std::uint64_t>(config.output.thermo_every);
  for (double t : config.output.snapshot_times) {
    const auto step = static_cast<std::uint64_t>(std::llround(t / config.model.time_step));
    if (step > 0 && step < schedule.total_steps) schedule.snapshot_steps.push_back(step);
  }
  std::sort(schedule.snapshot_steps.begin(), schedule.snapshot_steps.end());
  // Ten settle checks per window.
  schedule.settle_every = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(settle_window(config.run) / 10.0 / config.model.time_step)));
  schedule.snapshot_steps.erase(std::unique(schedule.snapshot_steps.begin(), schedule.snapshot_steps.end()),
                                schedule.snapshot_steps.end());
  schedule.initial_energy = initial_energy;
  return schedule;
}

// Starts the run (set-up, initial files) or resumes it from its checkpoint. A
// new run's box is the set-up's (an open box may have been enlarged to hold
// the partners): `config` takes it, and config.toml records it for --resume.
struct ResumedFrom {
  std::uint64_t step = 0;
  nlohmann::json code;  // the version that wrote the checkpoint (null before checkpoints recorded it)
  std::vector<std::string> warnings;
};

// The configuration as a resumed run will read it back from config.toml.
Config as_recorded(const Config& c) { return read_config_keys(toml::parse(to_toml_text(c))); }

// Why checkpoint `c` (at `path`) cannot continue a run of `config` in `dir`
// (resume_conflict); `warning` receives a note for a checkpoint without a record.
std::string conflict_with(const Checkpoint& c, const std::string& path, const std::string& dir, const Config& config,
                          std::string* warning) {
  const nlohmann::json record = c.metadata.value("trajectory", nlohmann::json(nullptr));
  if (!record.is_object()) {
    if (warning)
      *warning = fmt::format("{} predates trajectory records: whether config.toml's settings are the ones it was "
                             "run with cannot be checked (the box and the contact law are)",
                             path);
    return "";
  }
  const int version = record.value("version", 0);
  if (version != kTrajectoryVersion)
    return fmt::format("{} was written under trajectory version {}, this build runs version {} (the law's "
                       "arithmetic or the checkpoint's contents changed): start the run again",
                       path, version, kTrajectoryVersion);
  const std::vector<std::string> differ = trajectory_differences(record, config, "config.toml", "checkpoint.bin");
  if (!differ.empty())
    return fmt::format("{} was written by a run of other settings: {}. Set config.toml back, or start a new run "
                       "(--overwrite)",
                       path, fmt::join(differ, "; "));
  const std::string initial = record.value("initial_grains", std::string());
  const std::string here = file_digest(path_in(dir, "initial.grains"));
  if (!initial.empty() && !here.empty() && initial != here)
    return fmt::format("{} is another run's: it did not start from this folder's initial.grains", path);
  return "";
}

Simulation start_or_resume(Config& config, const JobOptions& options, RunContext& ctx, ResumedFrom& resumed) {
  const std::string& dir = options.out_dir;
  const ContactLaw contact_law = make_contact_law(config.material, config.model);
  if (options.resume) {
    const std::string path = path_in(dir, "checkpoint.bin");
    Checkpoint c = read_checkpoint(path);
    if (c.metadata.value("box", 0.0) != config.collision.box)
      throw InputError("checkpoint " + path, "box", "does not match config.toml");
    // Checkpoints from before model.contact existed are the reference law's.
    const std::string law = c.metadata.value("contact_law", std::string(kRingl2012Law));
    if (law != config.model.contact)
      throw InputError("checkpoint " + path, "contact law \"" + law + "\"",
                       "does not match config.toml's model.contact = \"" + config.model.contact +
                           "\": a run continues under the law it started with");
    std::string warning;
    if (const std::string conflict = conflict_with(c, path, dir, config, &warning); !conflict.empty())
      throw InputError("--resume", dir, conflict);
    if (!warning.empty()) resumed.warnings.push_back(warning);
    resumed.step = c.metadata["step"].get<std::uint64_t>();
    const double checkpoint_time = c.metadata.value("time", 0.0);
    if (run_steps(config) < resumed.step)
      throw InputError("collision.duration", format_value(config.collision.duration),
                       fmt::format("ends before the checkpoint's time, {} s (step {}): a resumed run goes on from it",
                                   format_value(checkpoint_time), resumed.step));
    resumed.code = c.metadata.value("code", nlohmann::json(nullptr));
    ctx = context_of(c.metadata);
    // A checkpoint without a record: the next one carries this run's.
    if (!ctx.trajectory.is_object())
      ctx.trajectory = trajectory_record(as_recorded(config), file_digest(path_in(dir, "initial.grains")));
    // What --set changed (duration, threads, output) holds for later resumes too.
    write_text_atomically(path_in(dir, "config.toml"), to_toml_text(config));
    const Box box{config.collision.box, config.collision.boundary == "periodic"};
    Simulation::Restart restart{resumed.step, std::move(c.reference_positions)};
    restart.dissipated = dissipation_from_json(c.metadata.value("dissipated", nlohmann::json::object()));
    restart.neighbor_builds = c.metadata.value("neighbor_builds", std::uint64_t{0});
    restart.history = history_from_json(c.metadata.value("history", nlohmann::json::array()));
    return Simulation(std::move(c.particles), box, contact_law, config.engine, restart);
  }
  prepare_new_run_folder(dir, options.overwrite);
  CollisionSetup setup = set_up_collision(config.material, config.collision, config.model);
  // check_run_length counted the grains it grows; clusters from files are counted once read.
  if (!config.collision.cluster_a.empty()) check_run_cost(config, static_cast<double>(setup.particles.size()));
  ctx.setup = setup_json(setup, config.collision);
  config.collision.box = setup.box.side;
  write_text_atomically(path_in(dir, "config.toml"), to_toml_text(config));
  Simulation sim(std::move(setup.particles), setup.box, contact_law, config.engine);
  const Energies e0 = sim.energies();
  ctx.initial_energy = e0.total();
  ctx.initial_kinetic = e0.translational + e0.rotational;
  write_grain_file(path_in(dir, "initial.grains"), state_file_metadata(sim, config.material), sim.particles());
  ctx.trajectory = trajectory_record(as_recorded(config), file_digest(path_in(dir, "initial.grains")));
  if (config.output.pictures)
    render_by_origin(path_in(dir, "initial.png"), sim.particles(), sim.box(),
                     {static_cast<int>(config.output.image_size), false, "t = 0", {}});
  return sim;
}

// final.grains, the final snapshot and pictures.
void write_final_files(const std::string& dir, const Config& config, const Simulation& sim,
                       const CollisionOutcome& outcome) {
  write_grain_file(path_in(dir, "final.grains"), state_file_metadata(sim, config.material), sim.particles());
  write_snapshot_files(dir, fmt::format("snapshot-{:09d}", sim.steps()), sim.particles(), sim.box(), sim.steps(),
                       sim.time(), config.output, config.material, outcome);
  if (config.output.dumps && !config.output.snapshot_times.empty()) write_trajectory_dump(dir);
  if (!config.output.pictures) return;
  const int size = static_cast<int>(config.output.image_size);
  const std::vector<unsigned char> frame = picture_frame(config.output, outcome);
  render_by_origin(path_in(dir, "final.png"), sim.particles(), sim.box(),
                   {size, false, fmt::format("t = {:.3g} s, {}", sim.time(), outcome.outcome), frame});
  render_by_value(path_in(dir, "final-filling.png"), sim.particles(), sim.box(), outcome.local_filling_factor, 0.0,
                  0.5, "local filling factor", {size, true, fmt::format("t = {:.3g} s, cut-away", sim.time()), frame});
}

// Why the run ended and when its outcome settled (docs/collision.md, "Settled outcomes").
void add_settle_results(nlohmann::json& result, const SettleSettings& settle, const RunSchedule& schedule,
                        const RunContext& ctx, std::uint64_t end_step) {
  const bool stopped_early = settle.stop && ctx.settle.settled && end_step < schedule.total_steps;
  result["settled"] = ctx.settle.settled;
  result["settled_time"] = ctx.settle.settled ? nlohmann::json(ctx.settle.settled_time) : nlohmann::json(nullptr);
  result["end_reason"] = stopped_early ? (end_step > ctx.settle.settled_step ? "settled; ran on to the last snapshot"
                                                                              : "settled")
                                       : "t_end";
  result["settle"] = {{"stop_when_settled", settle.stop},
                      {"window", settle.window},
                      {"contact_change", settle.contact_change},
                      {"internal_energy", settle.internal_energy},
                      {"event_energy", settle.event_energy},
                      {"margin", settle.margin},
                      {"periodic", settle.periodic},
                      {"check_every_steps", schedule.settle_every},
                      {"waiting_for", ctx.settle.waiting_for},
                      {"census_changed_after_settling", ctx.settle.changed_after_settle}};
  if (!ctx.at_settle.is_null()) result["at_settle"] = ctx.at_settle;
  // A verdict on a run that never settled may still change: every place that
  // shows the outcome shows this with it (the CLI, sweep lines, Python).
  result["verdict_warning"] =
      ctx.settle.settled
          ? nlohmann::json(nullptr)
          : nlohmann::json(fmt::format(
                "the outcome had not settled by the end of the run, t = {} s ({}): it may still change; a longer "
                "collision.duration would tell (docs/collision.md, \"Settled outcomes\")",
                format_value(result.at("time").get<double>()),
                ctx.settle.waiting_for.empty() ? std::string("no settle check had run yet")
                                               : "unmet at the last settle check: " + ctx.settle.waiting_for));
}

}  // namespace

// The steps collision.duration holds: duration / dt, rounded.
std::uint64_t run_steps(const Config& config) {
  return static_cast<std::uint64_t>(std::llround(config.collision.duration / config.model.time_step));
}

nlohmann::json analyze_state(const Particles& particles, const Box& box, const ContactList& contacts,
                             std::uint64_t step, double time, const std::string& out_dir, const OutputSpec& output,
                             const Material& material) {
  const CollisionOutcome o = analyze_outcome(particles, box, contacts);
  if (!out_dir.empty()) {
    write_snapshot_files(out_dir, fmt::format("snapshot-{:09d}", step), particles, box, step, time, output, material,
                         o);
    if (output.pictures) {
      PictureSpec spec{static_cast<int>(output.image_size), true, fmt::format("t = {:.3g} s, cut-away", time),
                       picture_frame(output, o)};
      render_by_value(path_in(out_dir, "filling.png"), particles, box, o.local_filling_factor, 0.0, 0.5,
                      "local filling factor", spec);
    }
  }
  return to_json(o);
}

Config load_run_config(const std::string& run_dir, const std::vector<std::string>& overrides) {
  const std::string path = path_in(run_dir, "config.toml");
  if (!std::filesystem::exists(path))
    throw InputError("--resume", run_dir, "is not a run folder of `dustsim collide`: it has no config.toml");
  if (!std::filesystem::exists(path_in(run_dir, "checkpoint.bin")))
    throw InputError("--resume", run_dir, "has no checkpoint.bin yet: start the run again instead");
  return run_folder_config(run_dir, overrides, "a resumed run");
}

Config run_folder_config(const std::string& run_dir, const std::vector<std::string>& overrides,
                         const std::string& what) {
  const std::string path = path_in(run_dir, "config.toml");
  const Config saved = load_config(path, {});
  if (overrides.empty()) return saved;
  const Config c = load_config(path, overrides);
  const std::vector<std::string> differ = trajectory_differences(c, saved, "--set", "config.toml");
  if (!differ.empty())
    throw InputError("--set", fmt::format("{}", fmt::join(overrides, " ")),
                     fmt::format("changes what the run's trajectory depends on ({}): {} may change only "
                                 "collision.duration, engine.threads and output.* keys; start a new run for other "
                                 "settings",
                                 fmt::join(differ, "; "), what));
  return c;
}

std::string resume_conflict(const std::string& run_dir, const Config& config, std::string* warning) {
  const std::string path = path_in(run_dir, "checkpoint.bin");
  return conflict_with(read_checkpoint(path), path, run_dir, config, warning);
}

nlohmann::json run_collision_job(const Config& given, const JobOptions& options) {
  const auto wall_start = Clock::now();
  const std::string& dir = options.out_dir;
  Config config = given;  // with the box the set-up used
  RunContext ctx;
  ResumedFrom resumed;
  check_run_length(config);  // before anything is written
  Simulation sim = start_or_resume(config, options, ctx, resumed);
  for (const std::string& w : resumed.warnings)
    if (options.warn) options.warn(w);
  ctx.attempt_start = wall_start;
  const double setup_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
  RunSchedule schedule = make_schedule(config, ctx.initial_energy);
  const SettleSettings settle = settle_settings(config);
  if (ctx.settle.settled && settle.stop) schedule.settled_end = end_after_settling(schedule, ctx.settle.settled_step);

  const auto run_start = Clock::now();
  ThermoRow last;
  std::uint64_t end_step = 0;
  {
    JobObserver observer(dir, config, options, ctx, settle, schedule.total_steps, sim);
    end_step = run_collision(sim, schedule, observer);
    last = observer.last_row();
  }
  // Only a run resumed from a checkpoint taken at its very last step has no final row.
  if (last.step != sim.steps()) last = without_escaped(thermo_row(sim, schedule.initial_energy), ctx);
  const double run_seconds = std::chrono::duration<double>(Clock::now() - run_start).count();

  const ContactList final_contacts = sim.contact_pairs();
  CollisionOutcome outcome = analyze_outcome(sim.particles(), sim.box(), final_contacts, ctx.escaped);
  ctx.touched = ctx.touched || clusters_touch(sim.particles(), final_contacts);
  if (!ctx.touched) outcome.outcome = kNoContact;
  write_final_files(dir, config, sim, outcome);
  nlohmann::json result = to_json(outcome);
  result["energies"] = {{"kinetic_translational", last.kinetic_translational},
                        {"kinetic_rotational", last.kinetic_rotational},
                        {"contact", last.contact_energy},
                        {"dissipated", last.dissipated},
                        {"escaped", ctx.escaped_energy},
                        {"initial_total", schedule.initial_energy}};
  result.update(ctx.setup);
  result["steps"] = sim.steps();
  result["steps_run"] = sim.steps();
  result["time"] = sim.time();
  add_settle_results(result, settle, schedule, ctx, end_step);
  result["contact_law"] = config.model.contact;
  result["material_reading"] = reading_json(config.material);
  result["v_sound"] = sound_speed_json(config.material, result["clusters"]);
  if (sim.books_losses()) result["dissipated"] = to_json(sim.dissipated());
  result["resumed_from_step"] = resumed.step;
  result["trajectory_digest"] = ctx.trajectory.value("digest", std::string());
  if (!resumed.warnings.empty()) result["warnings"] = resumed.warnings;
  if (options.resume) result["resumed_from_code"] = resumed.code;
  result["neighbor_builds"] = sim.neighbors().builds();
  result["threads"] = sim.threads();
  result["wall_seconds"] = std::chrono::duration<double>(Clock::now() - wall_start).count();
  // This attempt and the earlier ones up to the checkpoint it continued from
  // (the work they did after their last checkpoint was done again, and is
  // counted once, here); null after a checkpoint that did not record its time.
  const std::optional<double> all_attempts = ctx.wall_seconds();
  result["wall_seconds_all_attempts"] = all_attempts ? nlohmann::json(*all_attempts) : nlohmann::json(nullptr);
  result["setup_seconds"] = setup_seconds;
  result["run_seconds"] = run_seconds;
  const double steps_run = static_cast<double>(sim.steps() - resumed.step);
  result["grain_steps_per_second"] =
      run_seconds > 0 ? static_cast<double>(sim.particles().size()) * steps_run / run_seconds : 0.0;
  result["config"] = to_json(config);
  result["code"] = version_json();
  write_text_atomically(path_in(dir, "results.json"), result.dump(2) + "\n");
  return result;
}

}  // namespace dustsim
