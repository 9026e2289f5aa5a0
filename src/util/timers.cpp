#include "util/timers.hpp"

#include <Teuchos_TimeMonitor.hpp>

#ifndef HAVE_TEUCHOS_KOKKOS_PROFILING
#error \
    "slipscale's phases are Kokkos profiling regions through Teuchos timers: Trilinos must be built with Teuchos_ENABLE_KokkosCore (HAVE_TEUCHOS_KOKKOS_PROFILING)"
#endif

namespace slipscale::util {

namespace {

struct PhaseName {
  const char* timer;
  const char* label;
};

PhaseName name_of(Phase p) {
  switch (p) {
    case Phase::element_assembly:
      return {"slipscale: element assembly", "element assembly and material update"};
    case Phase::residual_assembly:
      return {"slipscale: element assembly without tangent",
              "element assembly without tangent (within the above)"};
    case Phase::contact:
      return {"slipscale: contact", "contact search and mortar integration"};
    case Phase::linear_setup:
      return {"slipscale: linear setup", "linear solver setup"};
    case Phase::linear_solve:
      return {"slipscale: linear solve", "linear solve"};
    case Phase::direct_factorization:
      return {"slipscale: direct factorization", "direct numeric factorization"};
    case Phase::thermal_assembly:
      return {"slipscale: thermal assembly", "thermal assembly"};
    case Phase::thermal_contact:
      return {"slipscale: thermal contact", "thermal contact"};
    case Phase::thermal_solve:
      return {"slipscale: thermal solve", "thermal solve"};
    case Phase::field_output:
      return {"slipscale: field output", "field output"};
    case Phase::checkpoint:
      return {"slipscale: checkpoint", "checkpoint"};
    case Phase::mechanical_phase:
      return {"slipscale: step attempt (mechanical phase)", "mechanical phase"};
    case Phase::accepted_step:
      return {"slipscale: accepted step (measures, thermal phase)", "accepted steps"};
  }
  return {"slipscale: unknown", "unknown"};
}

}  // namespace

const char* timer_name(Phase p) {
  return name_of(p).timer;
}
const char* phase_label(Phase p) {
  return name_of(p).label;
}

double phase_seconds(Phase p) {
  auto t = Teuchos::TimeMonitor::lookupCounter(timer_name(p));
  return t.is_null() ? 0.0 : t->totalElapsedTime();
}

std::map<std::string, double> phase_timings(const std::vector<Phase>& phases) {
  std::map<std::string, double> out;
  for (Phase p : phases) out[phase_label(p)] = phase_seconds(p);
  return out;
}

// Trilinos is built with HAVE_TEUCHOS_KOKKOS_PROFILING (checked by CMake): a Teuchos timer
// pushes a Kokkos profiling region of its name while it runs.
std::map<std::string, int> phase_calls(const std::vector<Phase>& phases) {
  std::map<std::string, int> out;
  for (Phase p : phases) {
    auto t = Teuchos::TimeMonitor::lookupCounter(timer_name(p));
    out[phase_label(p)] = t.is_null() ? 0 : t->numCalls();
  }
  return out;
}

struct ScopedTimer::Impl {
  Teuchos::TimeMonitor monitor;
  explicit Impl(Phase p) : monitor(*Teuchos::TimeMonitor::getNewCounter(timer_name(p))) {}
};

ScopedTimer::ScopedTimer(Phase p) : impl_(new Impl(p)) {}
ScopedTimer::~ScopedTimer() {
  delete impl_;
}

}  // namespace slipscale::util
