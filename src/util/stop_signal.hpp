#pragma once
/// \file stop_signal.hpp
/// \brief SIGINT and SIGTERM turned into a request to stop at the next safe point (the end of
/// a nominal step, after a checkpoint) instead of an immediate exit.

namespace slipscale::util {

/// \brief Install the handlers (idempotent). A second signal of either kind, more than a second
/// after the first, exits at once.
void catch_stop_signals();
/// \brief The signal received since the handlers were installed (0: none).
int stop_signal();
/// \brief "SIGINT", "SIGTERM" or "signal N".
const char* signal_name(int sig);

}  // namespace slipscale::util
