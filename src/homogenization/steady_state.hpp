#pragma once
/// \file steady_state.hpp
/// \brief The steady-state stop of the sliding test: dragging ends once the averages of every
/// requested output over the last whole slip period L/v̄_T differ from those of the period
/// before by less than a relative tolerance (scene key averaging.steady_tolerance). Once the
/// response repeats with the slip period, any whole number of periods gives the averages of the
/// paper's fixed window [t₀, t₀ + T_avg] (§6), so the rest of the time line is skipped.
///
/// "The last whole period" is the one ending at the current step: the test runs after every
/// nominal dragging step once two periods lie behind, not only where a period counted from the
/// onset of dragging ends (any window of one period length averages a periodic response
/// alike). The default scene then stops after 3.69 T₀ instead of 4 T₀ (31 steps fewer); its
/// averages over [2.69, 3.69] T₀ agree with the full line's to 2.4e-10 (γ̄⁽¹⁾; k̄_m 3.8e-11).

#include <string>
#include <vector>

#include "homogenization/averages.hpp"

namespace slipscale::homogenization {

/// \brief The largest relative change of the watched averages between two periods.
struct PeriodChange {
  double change = 0.0;  ///< max over the outputs of |a_n − a_{n−1}| / |a_n|
  std::string output;   ///< the output that changed most
};

/// \brief When to test for the steady state and what to compare.
class SteadyStop {
 public:
  /// \param tolerance 0: never stop early. \param period L/v̄_T; \param drag_step Δt (µs), a
  /// whole fraction of the period (the scene checks it). \param outputs averages to compare
  /// (those the scene requests, outputs_of). \param not_periodic why the response cannot
  /// become periodic ("" if it can): then the stop never applies, and the run says why.
  SteadyStop(double tolerance, double period, double drag_step, std::vector<std::string> outputs,
             std::string not_periodic);

  /// \brief The stop is in effect (tolerance > 0 and the response can become periodic).
  bool active() const { return tolerance_ > 0.0 && not_periodic_.empty(); }
  double tolerance() const { return tolerance_; }
  double period() const { return period_; }
  const std::string& not_periodic() const { return not_periodic_; }
  /// \brief After this many nominal dragging steps two whole periods lie behind: the check is
  /// due (after every step from then on).
  bool due(int drag_steps_done) const;
  /// \brief The change between the periods ending at dragging time t_drag and the one before.
  PeriodChange change(const std::vector<SlidingStep>& steps, const AveragingSetup& setup,
                      double t_drag) const;
  /// \brief The last dragging time ≤ t_drag at which the check was due: t_drag itself once
  /// two periods lie behind (0 before).
  double last_due(double t_drag) const;

 private:
  double tolerance_, period_;
  int steps_per_period_;
  std::vector<std::string> outputs_;
  std::string not_periodic_;
};

/// \brief The averages the stop compares for a scene's outputs (DESIGN.md §1.9): k_m, k_d
/// always; gamma1, gamma2 with partitioning; theta_c_macro with the temperature jump.
std::vector<std::string> steady_outputs(bool partitioning, bool temperature_jump);

}  // namespace slipscale::homogenization
