// `dustsim export-lammps`: a collision as LAMMPS input, to run with the pair
// style dustsim/ringl2012 under dustsim-lammps (docs/lammps.md).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "common.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"
#include "dustsim/version.hpp"
#include "engine/spatial_order.hpp"
#include "experiments/collision_job.hpp"
#include "generate/collision_setup.hpp"
#include "io/atomic_file.hpp"
#include "io/grain_file.hpp"
#include "io/lammps_input.hpp"

namespace dustsim::cli {

namespace {

const char* const kWritten[] = {"config.toml", "initial.data", "in.collision"};

// A run folder's configuration (its config.toml beside its initial.grains),
// --set changing only what does not change its trajectory.
Config exported_run_config(const std::string& dir, const std::vector<std::string>& overrides) {
  for (const char* name : {"config.toml", "initial.grains"})
    if (!std::filesystem::exists(std::filesystem::path(dir) / name))
      throw InputError("--run", dir, fmt::format("is not a run folder of `dustsim collide`: it has no {}", name));
  return run_folder_config(dir, overrides, "a run exported with --run");
}

// The state to export: a run folder's initial.grains, or the collision the
// configuration sets up, as `dustsim collide` would (the same seeds, the same grains).
Particles initial_state(Config& config, const std::string& run_dir) {
  if (!run_dir.empty()) return read_grain_file((std::filesystem::path(run_dir) / "initial.grains").string()).particles;
  CollisionSetup setup = set_up_collision(config.material, config.collision, config.model);
  config.collision.box = setup.box.side;  // an open box enlarged to the room needed, as collide records it
  return std::move(setup.particles);
}

}  // namespace

void register_export_lammps(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string run, out;
    long dump_every = 0;
    bool overwrite = false;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "export-lammps",
      "Write a collision as LAMMPS input (data file, input script, config) for dustsim-lammps (docs/lammps.md)");
  add_common_options(*cmd, opts->common);
  cmd->add_option("--run", opts->run,
                  "A run folder of `dustsim collide`: export its config.toml and initial.grains (--set may change "
                  "collision.duration and output.* keys)");
  cmd->add_option("--out", opts->out, "The folder to write config.toml, initial.data and in.collision into")
      ->required();
  cmd->add_option("--dump-every", opts->dump_every,
                  "Steps between frames of trajectory.dump (default: a tenth of the run; the last step is always one)");
  cmd->add_flag("--overwrite", opts->overwrite, "Replace the three files where --out already holds them");
  cmd->callback([opts] {
    Config config = opts->run.empty() ? load(opts->common) : exported_run_config(opts->run, opts->common.overrides);
    require_ringl2012(config.model, "dustsim export-lammps (the pair style dustsim/ringl2012)");
    if (opts->dump_every < 0) throw InputError("--dump-every", std::to_string(opts->dump_every), "must be >= 0");
    const std::filesystem::path out(opts->out);
    for (const char* name : kWritten)
      if (std::filesystem::exists(out / name) && !opts->overwrite)
        throw InputError("--out", opts->out,
                         fmt::format("already holds {}; choose another folder, or --overwrite to replace it", name));
    Particles particles = initial_state(config, opts->run);
    const Box box{config.collision.box, config.collision.boundary == "periodic"};
    const std::uint64_t steps = run_steps(config);
    const std::uint64_t dump_every =
        opts->dump_every > 0 ? static_cast<std::uint64_t>(opts->dump_every) : std::max<std::uint64_t>(steps / 10, 1);

    const std::string made_by =
        fmt::format("dustsim export-lammps (dustsim {})", kGitVersion[0] != '\0' ? kGitVersion : kVersion);
    LammpsRun run;
    run.periodic = box.periodic;
    run.time_step = config.model.time_step;
    run.skin = config.engine.skin;
    const double max_radius =
        particles.size() == 0 ? 0.0 : *std::max_element(particles.radius.begin(), particles.radius.end());
    run.bin_size = lammps_bin_size(box.side, max_radius, run.skin);
    // Grains close in space close in the file, so close in LAMMPS's arrays
    // from the first step (LAMMPS sorts its atoms only every 1000 steps).
    permute(particles, spatial_order(particles.position, box, 2.0 * max_radius + run.skin));
    run.speed = config.collision.speed;
    run.steps = steps;
    run.thermo_every = static_cast<std::uint64_t>(config.output.thermo_every);
    run.dump_every = dump_every;
    run.header = fmt::format(
        "# A dustsim collision in LAMMPS: {} grains, v = {} m/s, b/R = {}, {} steps of {} s ({} box of {} m).\n"
        "# Written by {}. In this folder:\n"
        "#   mpirun -np 2 dustsim-lammps -in in.collision\n"
        "#   dustsim analyze trajectory.dump --config config.toml\n"
        "# dustsim's settle test and early stop, energy by mechanism and removal of fragments that leave an\n"
        "# open box are not part of a LAMMPS run: it runs the whole duration (docs/lammps.md).",
        particles.size(), format_value(config.collision.speed), format_value(config.collision.impact_parameter),
        steps, format_value(config.model.time_step), box.periodic ? "periodic" : "open", format_value(box.side),
        made_by);

    std::filesystem::create_directories(out);
    write_text_atomically((out / "config.toml").string(), to_toml_text(config));
    write_text_atomically((out / "initial.data").string(),
                          lammps_data_text(particles, box, config.material.density,
                                           fmt::format("LAMMPS data file: a dustsim collision, {}", made_by)));
    write_text_atomically((out / "in.collision").string(), lammps_input_text(run));
    if (opts->common.json) {
      print_json({{"out", opts->out}, {"grains", particles.size()}, {"steps", steps}, {"dump_every", dump_every}});
      return;
    }
    fmt::print("{} grains, {} steps: {}/in.collision, initial.data, config.toml\n", particles.size(), steps,
               opts->out);
    fmt::print("run it there with: mpirun -np 2 dustsim-lammps -in in.collision\n");
  });
}

}  // namespace dustsim::cli
