#include "util/stop_signal.hpp"

#include <unistd.h>
#include <csignal>
#include <cstdlib>
#include <ctime>

namespace slipscale::util {

namespace {

volatile std::sig_atomic_t received = 0;
volatile std::time_t received_at = 0;

extern "C" void on_stop(int sig) {
  // Asked again more than a second later: stop now. (Under mpiexec a signal to the process
  // group reaches each rank twice at once, directly and forwarded: that is one request.)
  if (received != 0) {
    if (std::time(nullptr) > received_at + 1) _exit(128 + sig);
    return;
  }
  received = sig;
  received_at = std::time(nullptr);
}

}  // namespace

void catch_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int stop_signal() {
  return received;
}

const char* signal_name(int sig) {
  switch (sig) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return sig == 0 ? "request (SLIPSCALE_STOP_AFTER_STEP)" : "a signal";
  }
}

}  // namespace slipscale::util
