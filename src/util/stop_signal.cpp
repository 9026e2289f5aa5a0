#include "util/stop_signal.hpp"

#include <csignal>
#include <cstdlib>
#include <unistd.h>

namespace slipscale::util {

namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void on_stop(int sig) {
  if (received != 0) _exit(128 + sig);  // asked twice: stop now
  received = sig;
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
