#include "core/interrupt.hpp"

#include <csignal>

namespace dustsim {

namespace {
volatile std::sig_atomic_t g_signal = 0;
extern "C" void record_signal(int sig) { g_signal = sig; }
}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, record_signal);
  std::signal(SIGTERM, record_signal);
}

int interrupt_signal() { return g_signal; }
void clear_interrupt() { g_signal = 0; }

}  // namespace dustsim
