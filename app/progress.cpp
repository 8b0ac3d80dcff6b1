#include "progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace dustsim::cli {

ProgressLine::ProgressLine(bool quiet)
    : enabled_(!quiet && isatty(fileno(stderr)) && std::getenv("CI") == nullptr) {}

ProgressLine::~ProgressLine() {
  if (printed_) fmt::print(stderr, "\n");
}

void ProgressLine::update(const ThermoRow& row, std::uint64_t total_steps) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!have_first_) {
    have_first_ = true;
    first_step_ = row.step;
    start_ = now;
  }
  // At most ten updates a second, and always the last one.
  if (row.step != total_steps && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double done = static_cast<double>(row.step - first_step_);
  const double left = static_cast<double>(total_steps - row.step);
  const std::string eta = done > 0 ? fmt::format("{:.0f} s", elapsed / done * left) : "-";
  fmt::print(stderr, "\r  step {}/{} ({:.0f} %)  t = {:.3e} s  ETA {}  contacts {}  fragments {}   ", row.step,
             total_steps, 100.0 * static_cast<double>(row.step) / static_cast<double>(total_steps), row.time, eta,
             row.contacts, row.fragments);
  std::fflush(stderr);
  printed_ = true;
}

}  // namespace dustsim::cli
