// dustsim: granular mechanics of colliding porous dust clusters.
#include <fmt/format.h>

#include <exception>

#include "common.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "dustsim/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"dustsim: discrete-element simulation of collisions of porous clusters of dust grains"};
  app.set_version_flag("--version", std::string(dustsim::kVersion) + " (" + dustsim::kGitVersion + ")");
  app.require_subcommand(1);
  dustsim::cli::register_material(app);
  dustsim::cli::register_pair(app);
  dustsim::cli::register_vfrag(app);
  dustsim::cli::register_grow(app);
  dustsim::cli::register_collide(app);
  dustsim::cli::register_analyze(app);
  dustsim::cli::register_run(app);
  dustsim::cli::register_sweep(app);
  dustsim::cli::register_report(app);
  dustsim::cli::register_table(app);
  dustsim::cli::register_export_lammps(app);
  dustsim::cli::register_keys(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const dustsim::InputError& e) {
    fmt::print(stderr, "dustsim: error: {}\n", e.what());
    return 2;
  } catch (const dustsim::Interrupted& e) {
    fmt::print(stderr, "\ndustsim: {}\n", e.what());
    return 128 + e.signal();
  } catch (const dustsim::SimulationError& e) {
    fmt::print(stderr, "dustsim: simulation stopped: {}\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    fmt::print(stderr, "dustsim: failed: {}\n", e.what());
    return 1;
  }
  return 0;
}
