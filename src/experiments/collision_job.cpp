#include "experiments/collision_job.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "analysis/outcome.hpp"
#include "dustsim/version.hpp"
#include "io/atomic_file.hpp"
#include "io/grain_file.hpp"
#include "io/json_report.hpp"
#include "io/pictures.hpp"
#include "io/snapshot_writers.hpp"

namespace dustsim {

namespace {

std::string path_in(const std::string& dir, const std::string& name) { return (std::filesystem::path(dir) / name).string(); }

nlohmann::json state_metadata(const Simulation& sim, const Material& mat) {
  return {{"kind", "state"}, {"density", mat.density}, {"box", sim.box().side}, {"step", sim.steps()},
          {"time", sim.time()}, {"time_step", sim.time_step()}};
}

// The time series, appended row by row and flushed, so a crash keeps every
// finished row (at most the last line can be cut short).
class TimeSeriesWriter {
 public:
  explicit TimeSeriesWriter(const std::string& path) : out_(path, std::ios::trunc) {
    if (!out_) throw std::runtime_error("cannot write " + path);
    out_ << "step,time,kinetic_translational,kinetic_rotational,contact_energy,dissipated,contacts,fragments,"
            "largest_fragment\n";
  }
  void append(const ThermoRow& r) {
    out_ << fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{},{},{}\n", r.step, r.time, r.kinetic_translational,
                        r.kinetic_rotational, r.contact_energy, r.dissipated, r.contacts, r.fragments,
                        r.largest_fragment);
    out_.flush();
  }

 private:
  std::ofstream out_;
};

void write_snapshot_files(const std::string& dir, const std::string& stem, const Particles& p, const Box& box,
                          std::uint64_t step, double time, const OutputSpec& output, const CollisionOutcome& outcome) {
  if (output.dumps) {
    const SnapshotFields fields{outcome.fragment_of, outcome.local_filling_factor};
    write_lammps_dump(path_in(dir, stem + ".dump"), p, box, step, fields);
    write_extended_xyz(path_in(dir, stem + ".xyz"), p, box, time, fields);
  }
  if (output.pictures) {
    PictureSpec spec{static_cast<int>(output.image_size), false, fmt::format("t = {:.3g} s", time)};
    render_by_origin(path_in(dir, stem + ".png"), p, box, spec);
  }
}

class JobObserver : public CollisionObserver {
 public:
  JobObserver(const std::string& dir, const OutputSpec& output, const JobOptions& options, std::uint64_t total)
      : dir_(dir), output_(output), options_(options), total_(total), series_(path_in(dir, "timeseries.csv")) {}

  void on_thermo(const Simulation&, const ThermoRow& row) override {
    series_.append(row);
    if (options_.progress) options_.progress(row, total_);
  }
  void on_snapshot(const Simulation& sim, double time) override {
    const CollisionOutcome o = analyze_outcome(sim.particles(), sim.box(), sim.contact_pairs());
    write_snapshot_files(dir_, fmt::format("snapshot-{:09d}", sim.steps()), sim.particles(), sim.box(), sim.steps(),
                         time, output_, o);
  }

 private:
  std::string dir_;
  const OutputSpec& output_;
  const JobOptions& options_;
  std::uint64_t total_;
  TimeSeriesWriter series_;
};

}  // namespace

nlohmann::json analyze_state(const Particles& particles, const Box& box, std::uint64_t step, double time,
                             const std::string& out_dir, const OutputSpec& output) {
  const CollisionOutcome o = analyze_outcome(particles, box, find_contacts(particles, box));
  if (!out_dir.empty()) {
    write_snapshot_files(out_dir, fmt::format("snapshot-{:09d}", step), particles, box, step, time, output, o);
    if (output.pictures) {
      PictureSpec spec{static_cast<int>(output.image_size), true, fmt::format("t = {:.3g} s, cut-away", time)};
      render_by_value(path_in(out_dir, "filling.png"), particles, box, o.local_filling_factor, 0.0, 0.5,
                      "local filling factor", spec);
    }
  }
  return to_json(o);
}

nlohmann::json run_collision_job(const Config& config, const JobOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(options.out_dir);
  const std::string& dir = options.out_dir;

  CollisionSetup setup = set_up_collision(config.material, config.collision);
  const std::size_t grains = setup.particles.size();
  const double setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  SimulationSettings engine = config.engine;
  engine.time_step = config.model.time_step;
  Simulation sim(std::move(setup.particles), setup.box, ContactModel(config.material, config.model), engine);
  write_grain_file(path_in(dir, "initial.grains"), state_metadata(sim, config.material), sim.particles());
  if (config.output.pictures)
    render_by_origin(path_in(dir, "initial.png"), sim.particles(), sim.box(),
                     {static_cast<int>(config.output.image_size), false, "t = 0"});

  RunSchedule schedule;
  schedule.total_steps = static_cast<std::uint64_t>(std::llround(config.collision.duration / config.model.time_step));
  schedule.thermo_every = static_cast<std::uint64_t>(config.output.thermo_every);
  for (double t : config.output.snapshot_times) {
    const auto step = static_cast<std::uint64_t>(std::llround(t / config.model.time_step));
    if (step > 0 && step < schedule.total_steps) schedule.snapshot_steps.push_back(step);
  }
  std::sort(schedule.snapshot_steps.begin(), schedule.snapshot_steps.end());
  schedule.snapshot_steps.erase(std::unique(schedule.snapshot_steps.begin(), schedule.snapshot_steps.end()),
                                schedule.snapshot_steps.end());
  schedule.initial_energy = sim.energies().total();

  const auto run_start = std::chrono::steady_clock::now();
  {
    JobObserver observer(dir, config.output, options, schedule.total_steps);
    run_collision(sim, schedule, observer);
  }
  const double run_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();

  write_grain_file(path_in(dir, "final.grains"), state_metadata(sim, config.material), sim.particles());
  const CollisionOutcome outcome = analyze_outcome(sim.particles(), sim.box(), sim.contact_pairs());
  write_snapshot_files(dir, fmt::format("snapshot-{:09d}", sim.steps()), sim.particles(), sim.box(), sim.steps(),
                       sim.time(), config.output, outcome);
  if (config.output.pictures) {
    const int size = static_cast<int>(config.output.image_size);
    render_by_origin(path_in(dir, "final.png"), sim.particles(), sim.box(),
                     {size, false, fmt::format("t = {:.3g} s, {}", sim.time(), outcome.outcome)});
    render_by_value(path_in(dir, "final-filling.png"), sim.particles(), sim.box(), outcome.local_filling_factor, 0.0,
                    0.5, "local filling factor", {size, true, fmt::format("t = {:.3g} s, cut-away", sim.time())});
  }

  nlohmann::json result = to_json(outcome);
  const ThermoRow last = thermo_row(sim, schedule.initial_energy);
  result["energies"] = {{"kinetic_translational", last.kinetic_translational},
                        {"kinetic_rotational", last.kinetic_rotational},
                        {"contact", last.contact_energy},
                        {"dissipated", last.dissipated},
                        {"initial_total", schedule.initial_energy}};
  nlohmann::json clusters = nlohmann::json::array();
  for (const ClusterInfo& c : setup.clusters) {
    nlohmann::json j = to_json(c.structure);
    j["source"] = c.source;
    j["max_probe_count"] = c.max_probe_count;
    clusters.push_back(j);
  }
  result["clusters"] = clusters;
  result["cluster_radius"] = setup.cluster_radius;
  result["impact_offset"] = setup.impact_offset;
  result["seeds"] = {{"master", config.collision.seed}, {"cluster_a", setup.seeds.cluster_a},
                     {"cluster_b", setup.seeds.cluster_b}, {"rotation", setup.seeds.rotation}};
  result["steps"] = sim.steps();
  result["time"] = sim.time();
  result["neighbor_builds"] = sim.neighbors().builds();
  result["threads"] = sim.threads();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result["wall_seconds"] = wall;
  result["setup_seconds"] = setup_seconds;
  result["run_seconds"] = run_seconds;
  result["grain_steps_per_second"] =
      run_seconds > 0 ? static_cast<double>(grains) * static_cast<double>(schedule.total_steps) / run_seconds : 0.0;
  result["config"] = to_json(config);
  result["code"] = version_json();
  write_text_atomically(path_in(dir, "results.json"), result.dump(2) + "\n");
  return result;
}

}  // namespace dustsim
