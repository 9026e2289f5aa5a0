#include "util/profile.hpp"

#include <sys/resource.h>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_StackedTimer.hpp>
#include <Teuchos_TimeMonitor.hpp>

namespace slipscale::util {

void start_profile() {
  Teuchos::TimeMonitor::setStackedTimer(Teuchos::rcp(new Teuchos::StackedTimer("slipscale")));
}

void report_profile(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, std::ostream& os) {
  auto timer = Teuchos::TimeMonitor::getStackedTimer();
  if (timer.is_null()) return;
  timer->stopBaseTimer();
  Teuchos::StackedTimer::OutputOptions opt;
  opt.output_fraction = true;
  opt.output_total_updates = true;
  opt.output_minmax = comm->getSize() > 1;
  opt.align_columns = true;
  opt.print_warnings = false;
  opt.drop_time = 1e-3 * timer->accumulatedTime();
  timer->report(os, comm, opt);
  timer->startBaseTimer();
}

double peak_rss_mb(const Teuchos::Comm<int>& comm) {
  struct rusage u {};
  getrusage(RUSAGE_SELF, &u);
  double mine = static_cast<double>(u.ru_maxrss) / 1024.0, most = mine;  // ru_maxrss is in kB
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, 1, &mine, &most);
  return most;
}

}  // namespace slipscale::util
