#pragma once
// A one-line progress display on a terminal: steps, simulated time, ETA,
// contacts and fragments. Silent when stderr is not a terminal, when the CI
// environment variable is set, or when asked to be quiet.
#include <chrono>
#include <cstdint>

#include "experiments/collision_run.hpp"

namespace dustsim::cli {

class ProgressLine {
 public:
  explicit ProgressLine(bool quiet);
  ~ProgressLine();
  void update(const ThermoRow& row, std::uint64_t total_steps);
  bool enabled() const { return enabled_; }

 private:
  bool enabled_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_{};
  std::uint64_t first_step_ = 0;
  bool have_first_ = false;
};

}  // namespace dustsim::cli
