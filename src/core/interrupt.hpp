#pragma once
// SIGINT and SIGTERM ask a long run to stop cleanly: the handler only records
// the signal; the step loop polls it, writes a checkpoint and unwinds with
// Interrupted, which main() turns into a message and exit status 128 + signal.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace dustsim {

// The handlers SIGINT and SIGTERM had before install_interrupt_handlers().
struct SignalHandlers {
  void (*sigint)(int) = nullptr;
  void (*sigterm)(int) = nullptr;
};
SignalHandlers install_interrupt_handlers();
// Puts back the handlers install_interrupt_handlers() returned.
void restore_signal_handlers(const SignalHandlers& previous);
// The signal received (SIGINT, SIGTERM), or 0.
int interrupt_signal();
// For tests: forget a received signal.
void clear_interrupt();
// For tests: behave as if `signal` had arrived.
void raise_interrupt(int signal);
// The waits outside the step loop (growing clusters, the two-grain searches,
// the analysis of large states) call this often enough that a signal stops
// them within a second: throws Interrupted ("interrupted by signal N while
// <doing>") if SIGINT or SIGTERM arrived. Costs one relaxed atomic load.
void throw_if_interrupted(const char* doing);

class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& what, std::uint64_t step = 0)
      : std::runtime_error(what), signal_(signal), step_(step) {}
  int signal() const { return signal_; }
  // The step of the checkpoint written on the way out (0 if none).
  std::uint64_t step() const { return step_; }

 private:
  int signal_;
  std::uint64_t step_;
};

// A run stopped because its state became unphysical (non-finite values,
// overlaps beyond any physical bound, energy growing): the message says where.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dustsim
