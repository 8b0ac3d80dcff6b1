#pragma once
// Runs a study's jobs into a study folder, resumably:
//   STUDY/manifest.json        what the folder is for (checked on every rerun)
//   STUDY/jobs/<id>/           one collision run folder per job (see collision_job.hpp)
// A job is finished when its results.json exists (written atomically, last)
// and reads as a collision's results (a damaged one is redone). A job folder
// without it is from an interrupted attempt: the job continues from its
// checkpoint.bin if that is a checkpoint of the same job (its config.toml
// matches, and the checkpoint's trajectory record: run_identity.hpp), else it
// is redone from scratch; a job that failed
// (error.txt) is redone from scratch. SIGINT/SIGTERM (with
// install_interrupt_handlers()) checkpoint the running jobs and start no more.
// Each job is claimed while it runs (STUDY/locks/<id>.lock, flock): a job that
// another process is running is left to it, so sweeps of one folder can run
// side by side.
// Jobs are split between processes by index (job k belongs to task k mod K), so
// array tasks and MPI ranks share one folder without a scheduler of our own.
#include <functional>
#include <string>

#include "sweep/study.hpp"

namespace dustsim {

struct SweepOptions {
  std::string study_dir;
  int parallel = 1;         // jobs run at once in this process
  int threads_per_job = 1;  // engine threads of each job
  int task_index = 0;       // this process's share: jobs with index % task_count == task_index
  int task_count = 1;
  std::function<void(const std::string&)> log;  // one line per finished job
};

struct SweepSummary {
  std::size_t total = 0;    // jobs in the study
  std::size_t assigned = 0; // jobs of this task
  std::size_t skipped = 0;  // already finished
  std::size_t ran = 0;      // finished now
  std::size_t failed = 0;   // errors (jobs/<id>/error.txt)
  std::size_t interrupted = 0;  // stopped by a signal with a checkpoint written
  std::size_t busy = 0;     // running in another process
};

// Throws InputError if the folder belongs to a different study or the task split is invalid.
SweepSummary run_sweep(const Study& study, const SweepOptions& options);

// The folder of a job and whether it is finished.
std::string job_dir(const std::string& study_dir, const StudyJob& job);
bool job_finished(const std::string& study_dir, const StudyJob& job);

}  // namespace dustsim
