#include "core/interrupt.hpp"

#include <atomic>
#include <csignal>

#include <fmt/format.h>

namespace dustsim {

namespace {
// Written by the handler, read by every worker thread: a lock-free atomic is
// both async-signal-safe and free of data races.
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);
extern "C" void record_signal(int sig) { g_signal = sig; }
}  // namespace

SignalHandlers install_interrupt_handlers() {
  SignalHandlers previous;
  previous.sigint = std::signal(SIGINT, record_signal);
  previous.sigterm = std::signal(SIGTERM, record_signal);
  return previous;
}

void restore_signal_handlers(const SignalHandlers& previous) {
  if (previous.sigint != SIG_ERR) std::signal(SIGINT, previous.sigint);
  if (previous.sigterm != SIG_ERR) std::signal(SIGTERM, previous.sigterm);
}

int interrupt_signal() { return g_signal; }
void clear_interrupt() { g_signal = 0; }
void raise_interrupt(int signal) { g_signal = signal; }

void throw_if_interrupted(const char* doing) {
  if (const int sig = g_signal.load(std::memory_order_relaxed); sig != 0)
    throw Interrupted(sig, fmt::format("interrupted by signal {} while {}", sig, doing));
}

}  // namespace dustsim
