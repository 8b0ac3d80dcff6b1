// `dustsim sweep` and `dustsim report`: studies over many collisions.
#include <fmt/format.h>
#include <omp.h>

#include <cstdlib>
#include <filesystem>
#include <optional>

#include "common.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "sweep/report.hpp"
#include "sweep/study.hpp"
#include "sweep/study_results.hpp"
#include "sweep/sweep_runner.hpp"

namespace dustsim::cli {

namespace {

// Rank and size from an MPI launcher's environment (OpenMPI, MPICH/PMI) or a
// Slurm job step, so `mpirun -np K dustsim sweep ...` splits the jobs without
// linking an MPI library.
std::optional<std::pair<int, int>> launcher_task() {
  const std::pair<const char*, const char*> vars[] = {
      {"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"}, {"PMI_RANK", "PMI_SIZE"}, {"SLURM_PROCID", "SLURM_NTASKS"}};
  for (const auto& [rank, size] : vars) {
    const char* r = std::getenv(rank);
    const char* s = std::getenv(size);
    if (r && s) return std::pair{std::atoi(r), std::atoi(s)};
  }
  return std::nullopt;
}

// The report of a study folder: its results, its law's measured dimer
// break-up speed (beside the report's velocity unit), the tables.
ReportSummary report_of(const std::string& study_dir, bool skip_damaged) {
  const StudyResults study = load_study_results(study_dir);
  check_damaged(study, study_dir, skip_damaged);
  return write_report(study, study_dir, [](const Config& c) {
    return find_fragmentation_velocity(c.material, c.model, 1e-4, c.run.allow_long_run);
  });
}

// Runs the figure script on a report folder; returns its exit status (0 if skipped).
int make_figures(const std::string& report_dir) {
  const std::filesystem::path script = std::filesystem::path(DUSTSIM_SOURCE_DIR) / "scripts/figures/make_figures.py";
  if (!std::filesystem::exists(script)) {
    fmt::print("figures skipped: {} not found\n", script.string());
    return 0;
  }
  // Debian's python3 carries matplotlib; a python3 earlier on PATH may not.
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = fmt::format("'{}' '{}' '{}'", python, script.string(), report_dir);
  const int rc = std::system(cmd.c_str());
  if (rc != 0) fmt::print(stderr, "dustsim: the figure script failed ({}): {}\n", rc, cmd);
  return rc == 0 ? 0 : 1;
}

}  // namespace

void register_sweep(CLI::App& app) {
  struct Options {
    std::string study, out;
    bool quick = false, json = false, report = false;
    int parallel = 0, threads_per_job = 1;
    std::optional<int> task_index, task_count;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("sweep", "Run a study: a grid of collisions, resumable and distributable");
  cmd->add_option("STUDY", opts->study, "Study file (e.g. examples/ringl2012/phase-diagram.toml)")->required();
  cmd->add_option("--out", opts->out, "Study folder (default runs/<study name>[-quick])");
  cmd->add_flag("--quick", opts->quick, "Run the study's scaled-down [quick] version (minutes)");
  cmd->add_option("--parallel", opts->parallel, "Jobs at once in this process (default: cores / threads per job)");
  cmd->add_option("--threads-per-job", opts->threads_per_job, "Engine threads of each job")->capture_default_str();
  cmd->add_option("--task-index", opts->task_index, "This task's index, 0-based (job arrays; MPI sets it itself)");
  cmd->add_option("--task-count", opts->task_count, "Number of tasks sharing the study folder");
  cmd->add_flag("--report", opts->report, "Write the report when this task is done (single-task runs)");
  cmd->add_flag("--json", opts->json, "Print the summary as JSON");
  cmd->callback([opts] {
    const Study study = load_study(opts->study, opts->quick);
    SweepOptions so;
    so.study_dir = opts->out.empty() ? fmt::format("runs/{}{}", study.name, opts->quick ? "-quick" : "") : opts->out;
    if (opts->threads_per_job < 1)
      throw InputError("--threads-per-job", std::to_string(opts->threads_per_job), "must be >= 1");
    so.threads_per_job = opts->threads_per_job;
    so.parallel = opts->parallel > 0 ? opts->parallel : std::max(1, omp_get_num_procs() / opts->threads_per_job);
    const auto launcher = launcher_task();
    so.task_index = opts->task_index.value_or(launcher ? launcher->first : 0);
    so.task_count = opts->task_count.value_or(launcher ? launcher->second : 1);
    if (!opts->json) so.log = [](const std::string& line) { fmt::print("{}\n", line); std::fflush(stdout); };
    if (!opts->json)
      fmt::print("study {}: {} jobs, task {} of {}, {} at once, into {}/\n", study.name, study.jobs.size(),
                 so.task_index, so.task_count, so.parallel, so.study_dir);
    install_interrupt_handlers();
    const SweepSummary s = run_sweep(study, so);
    if (s.interrupted > 0 || interrupt_signal() != 0)
      throw Interrupted(interrupt_signal(),
                        fmt::format("sweep interrupted: {} finished before, {} ran, {} stopped with a checkpoint; the "
                                    "same command continues them",
                                    s.skipped, s.ran, s.interrupted));
    if (opts->report) {
      const ReportSummary r = report_of(so.study_dir, false);
      for (const std::string& dir : r.table_dirs)
        if (make_figures(dir) != 0) throw std::runtime_error("figures failed");
    }
    if (opts->json)
      print_json({{"study", study.name}, {"folder", so.study_dir}, {"jobs", s.total}, {"assigned", s.assigned},
                  {"skipped", s.skipped}, {"ran", s.ran}, {"failed", s.failed}, {"busy", s.busy}});
    else
      fmt::print("done: {} finished before, {} ran, {} failed, {} left to another process, of {} for this task\n",
                 s.skipped, s.ran, s.failed, s.busy, s.assigned);
    if (s.failed > 0) throw std::runtime_error(fmt::format("{} jobs failed (see jobs/<id>/error.txt)", s.failed));
  });
}

void register_report(CLI::App& app) {
  struct Options {
    std::string dir;
    bool no_figures = false, skip_damaged = false;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("report", "Aggregate a study folder into tables and figures (STUDY/report/)");
  cmd->add_option("STUDY_DIR", opts->dir, "The study folder a sweep wrote")->required();
  cmd->add_flag("--no-figures", opts->no_figures, "Only the tables");
  cmd->add_flag("--skip-damaged", opts->skip_damaged,
                "Leave out jobs whose results.json is damaged (else they are an error naming each)");
  cmd->callback([opts] {
    const ReportSummary r = report_of(opts->dir, opts->skip_damaged);
    fmt::print("report of {} finished jobs (of {}) in {}/\n", r.finished, r.jobs, r.report_dir);
    if (!opts->no_figures)
      for (const std::string& dir : r.table_dirs)
        if (make_figures(dir) != 0) throw std::runtime_error("figures failed");
  });
}

}  // namespace dustsim::cli
