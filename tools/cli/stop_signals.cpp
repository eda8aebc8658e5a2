// Async-signal-safe stop flag (see stop_signals.h). A second signal while
// the run is winding down kills the process the default way.
#include "stop_signals.h"

#include <csignal>

namespace ninety::cli {

namespace {
volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_stop_signal(int signal_number) {
  g_stop = 1;
  std::signal(signal_number, SIG_DFL);
}
}  // namespace

void install_stop_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

bool stop_requested() { return g_stop != 0; }

}  // namespace ninety::cli
