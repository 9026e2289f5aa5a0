#pragma once
/// \file profile.hpp
/// \brief Where a run's time and memory go: the tree of its Teuchos timers (Teuchos
/// StackedTimer: every phase of util/timers.hpp, and the Tpetra, Belos and MueLu timers inside
/// them) and its peak resident memory.

#include <Teuchos_Comm.hpp>
#include <Teuchos_RCP.hpp>
#include <ostream>

namespace slipscale::util {

/// \brief A fresh stacked timer for the Teuchos timers from now on (collective by convention:
/// call it on every rank at the same point).
void start_profile();
/// \brief The timer tree since start_profile (collective): per timer its time (the mean over
/// ranks, with their min and max), the share of its parent, the number of calls; timers
/// under 0.1 % of the run left out.
void report_profile(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, std::ostream& os);
/// \brief The largest peak resident set size of a rank so far, MB (collective).
double peak_rss_mb(const Teuchos::Comm<int>& comm);

}  // namespace slipscale::util
