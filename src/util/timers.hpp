#pragma once
/// \file timers.hpp
/// \brief The phases whose wall time every run reports (DESIGN.md §6), each named once: its
/// Teuchos timer (timings.txt, the stacked tree of profile.txt and --profile), its Kokkos
/// profiling region (the same name, for Kokkos Tools) and its label in summary.json.

#include <map>
#include <string>
#include <vector>

namespace slipscale::util {

enum class Phase {
  element_assembly,      ///< material update and element residual/tangent
  residual_assembly,     ///< the element assemblies without tangent, inside element_assembly
  contact,               ///< contact search, segmentation and mortar integration
  linear_setup,          ///< factorization or preconditioner setup (both systems)
  linear_solve,          ///< linear solves (both systems)
  direct_factorization,  ///< numeric factorizations (KLU2, banded LU) inside linear_setup
  thermal_assembly,      ///< conduction matrix and loads
  thermal_contact,       ///< mortar matrices of the thermal contact
  thermal_solve,         ///< the thermal linear solve
  field_output,          ///< field frames: point fields and the HDF5/XDMF writes
  checkpoint,            ///< checkpoints written
  mechanical_phase,      ///< a sliding-test step attempt: predictor, contact enforcement, Newton
  accepted_step,         ///< an accepted step: reactions, measures, thermal phase, commit
};

/// \brief The Teuchos timer name of a phase ("slipscale: ...").
const char* timer_name(Phase p);
/// \brief Its label in summary.json's `timings`.
const char* phase_label(Phase p);
/// \brief Seconds accumulated so far by the phase's timer (0 if it never ran).
double phase_seconds(Phase p);
/// \brief label → seconds for the given phases.
std::map<std::string, double> phase_timings(const std::vector<Phase>& phases);
/// \brief label → how many times each phase's timer ran (element assembly: evaluations).
std::map<std::string, int> phase_calls(const std::vector<Phase>& phases);

/// \brief Times a scope into the phase's Teuchos timer, inside a Kokkos profiling region.
class ScopedTimer {
 public:
  explicit ScopedTimer(Phase p);
  ~ScopedTimer();
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace slipscale::util
