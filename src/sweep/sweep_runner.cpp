#include "sweep/sweep_runner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "experiments/collision_job.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/config.hpp"
#include "io/json_report.hpp"
#include "sweep/study_results.hpp"

namespace dustsim {

namespace fs = std::filesystem;

std::string job_dir(const std::string& study_dir, const StudyJob& job) {
  return (fs::path(study_dir) / "jobs" / job.id).string();
}

bool job_finished(const std::string& study_dir, const StudyJob& job) {
  // A results.json that is damaged (unreadable, not a collision's results) is
  // not a finished job: the sweep redoes it.
  return run_results_problem((fs::path(job_dir(study_dir, job)) / "results.json").string()).empty();
}

namespace {

void check_or_write_manifest(const Study& study, const std::string& dir) {
  const fs::path path = fs::path(dir) / "manifest.json";
  const nlohmann::json mine = study.manifest();
  if (fs::exists(path)) {
    std::ifstream in(path);
    nlohmann::json theirs = nlohmann::json::parse(in, nullptr, false);
    if (theirs.is_discarded() || theirs.value("jobs", nlohmann::json()) != mine["jobs"] ||
        theirs.value("config", nlohmann::json()) != mine["config"])
      throw InputError("study folder", dir,
                       "holds a different study (its manifest.json differs from this study file" +
                           std::string(study.quick ? " with --quick" : "") + "); choose another --out");
    return;
  }
  write_text_atomically(path.string(), mine.dump(2) + "\n");
}

// A claim on one job across processes, so that two sweeps of one folder (two
// terminals, overlapping task splits) do not run the same job: an exclusive
// flock(2) on STUDY/locks/<id>.lock, held while the job runs and released
// when its holder ends, however it ends. Where the file system has no flock
// (ENOSYS, ENOLCK) the job runs unclaimed, as without this lock.
class JobClaim {
 public:
  JobClaim(const std::string& study_dir, const std::string& id) {
    const fs::path dir = fs::path(study_dir) / "locks";
    fs::create_directories(dir);
    const std::string path = (dir / (id + ".lock")).string();
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot open the job's lock file " + path);
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      busy_ = errno == EWOULDBLOCK;
      ::close(fd_);
      fd_ = -1;
    }
  }
  ~JobClaim() {
    if (fd_ >= 0) ::close(fd_);
  }
  JobClaim(const JobClaim&) = delete;
  JobClaim& operator=(const JobClaim&) = delete;
  // Another process holds the job.
  bool busy() const { return busy_; }

 private:
  int fd_ = -1;
  bool busy_ = false;
};

// Whether boxes a and b [m] are the same to the last digit a TOML file keeps.
bool same_box(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

// The configuration to continue an interrupted job with, if its folder holds a
// checkpoint of this very job: its config.toml is the job's configuration but
// for the thread count (which does not change the bits, docs/performance.md)
// and, in an open box, a box the set-up enlarged to hold the partners. Else
// `why` says why the job starts again (empty: there was nothing to continue);
// when it continues, `why` names a checkpoint written by another version.
// A folder with error.txt failed and is redone from scratch.
std::optional<Config> resumable(const std::string& dir, Config job_config, std::string& why) {
  const fs::path folder(dir);
  if (!fs::exists(folder / "checkpoint.bin")) return std::nullopt;
  if (fs::exists(folder / "error.txt")) {
    why = "the earlier attempt failed (error.txt)";
    return std::nullopt;
  }
  Config saved;
  try {
    saved = load_run_config(dir);
  } catch (const std::exception& e) {
    why = std::string("its config.toml does not load: ") + e.what();
    return std::nullopt;
  }
  const double box = saved.collision.box, asked = job_config.collision.box;
  const bool enlarged = job_config.collision.boundary == "open" && box > asked;
  if (!same_box(box, asked) && !enlarged) {
    why = fmt::format("its box {} m is not this job's {} m", box, asked);
    return std::nullopt;
  }
  saved.engine.threads = job_config.engine.threads;
  job_config.collision.box = box;
  if (to_toml_text(saved) != to_toml_text(job_config)) {
    why = "its config.toml is another job's";
    return std::nullopt;
  }
  try {
    // A checkpoint of other settings or another initial state than the
    // folder's (run_identity.hpp) is not this job's.
    std::string warning;
    if (const std::string conflict = resume_conflict(dir, saved, &warning); !conflict.empty()) {
      why = conflict;
      return std::nullopt;
    }
    const Checkpoint c = read_checkpoint((folder / "checkpoint.bin").string());
    const nlohmann::json code = c.metadata.value("code", nlohmann::json(nullptr));
    if (code != version_json())
      why = fmt::format(" (its checkpoint written by {})", code.is_null() ? std::string("an earlier version")
                                                                            : code.value("git", std::string("?")));
  } catch (const std::exception& e) {
    why = std::string("its checkpoint does not load: ") + e.what();
    return std::nullopt;
  }
  return saved;
}

// Runs one job into its folder, continuing from its checkpoint where an
// earlier attempt left a usable one, else from scratch; `note` says which.
// Errors of the run itself, resumed or not, reach the caller (error.txt), and
// the last good checkpoint stays.
nlohmann::json run_job(const Config& config, const std::string& dir, std::string& note) {
  std::string why;
  if (const std::optional<Config> saved = resumable(dir, config, why)) {
    nlohmann::json r = run_collision_job(*saved, {dir, true, {}});
    note = fmt::format(", resumed at step {}{}", r["resumed_from_step"].get<std::uint64_t>(), why);
    return r;
  }
  if (!why.empty()) note = ", started again: " + why;
  fs::remove_all(dir);  // the remains of an attempt without a usable checkpoint
  return run_collision_job(config, {dir, false, {}});
}

}  // namespace

SweepSummary run_sweep(const Study& study, const SweepOptions& opt) {
  if (opt.task_count < 1 || opt.task_index < 0 || opt.task_index >= opt.task_count)
    throw InputError("--task-index", fmt::format("{} of {}", opt.task_index, opt.task_count),
                     "must be in [0, task count)");
  if (opt.parallel < 1) throw InputError("--parallel", std::to_string(opt.parallel), "must be >= 1");
  fs::create_directories(fs::path(opt.study_dir) / "jobs");
  check_or_write_manifest(study, opt.study_dir);

  SweepSummary summary;
  summary.total = study.jobs.size();
  std::vector<const StudyJob*> todo;
  for (std::size_t k = 0; k < study.jobs.size(); ++k) {
    if (static_cast<int>(k % static_cast<std::size_t>(opt.task_count)) != opt.task_index) continue;
    ++summary.assigned;
    if (job_finished(opt.study_dir, study.jobs[k]))
      ++summary.skipped;
    else
      todo.push_back(&study.jobs[k]);
  }

  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k; interrupt_signal() == 0 && (k = next++) < todo.size();) {
      const StudyJob& job = *todo[k];
      const std::string dir = job_dir(opt.study_dir, job);
      const auto start = std::chrono::steady_clock::now();
      std::string line, note;
      enum { kRan, kFailed, kInterrupted, kBusy, kDone } status = kFailed;
      std::optional<JobClaim> claim;  // held until error.txt is written
      try {
        claim.emplace(opt.study_dir, job.id);
        if (claim->busy() || job_finished(opt.study_dir, job)) {
          // Another process runs it (or has just finished it): leave it be.
          status = claim->busy() ? kBusy : kDone;
          const std::lock_guard<std::mutex> lock(mutex);
          (status == kBusy ? summary.busy : summary.skipped)++;
          if (opt.log && status == kBusy) opt.log(fmt::format("{}: running in another process, left to it", job.id));
          continue;
        }
        Config config = study.job_config(job);
        config.engine.threads = opt.threads_per_job;
        const nlohmann::json r = run_job(config, dir, note);
        status = kRan;
        line = fmt::format("{}: {} N_s = {:.3f} X = {:.3f} phi = {:.3f}{}", job.id, r["outcome"].get<std::string>(),
                           r["n_s"].get<double>(), r["x"].get<double>(), r["filling_factor"].get<double>(),
                           r.value("settled", true) ? "" : ", not settled");
      } catch (const Interrupted& e) {
        status = kInterrupted;  // its checkpoint is written: the next sweep continues it
        line = fmt::format("{}: stopped by signal {} at step {}, checkpoint written", job.id, e.signal(), e.step());
      } catch (const std::exception& e) {
        line = fmt::format("{}: FAILED: {}", job.id, e.what());
        std::error_code ec;
        fs::create_directories(dir, ec);
        std::ofstream(fs::path(dir) / "error.txt") << e.what() << "\n";
      }
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::lock_guard<std::mutex> lock(mutex);
      (status == kRan ? summary.ran : status == kFailed ? summary.failed : summary.interrupted)++;
      if (opt.log)
        opt.log(fmt::format("[{}/{}] {} ({:.1f} s{})", summary.skipped + summary.ran + summary.failed,
                            summary.assigned, line, seconds, note));
    }
  };
  std::vector<std::thread> pool;
  const int workers = std::min<int>(opt.parallel, static_cast<int>(std::max<std::size_t>(todo.size(), 1)));
  for (int w = 0; w < workers; ++w) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  return summary;
}

}  // namespace dustsim
