#pragma once
/// \file sliding_record.hpp
/// \brief What the sliding test records (DESIGN.md §1.8; paper §3, §6): per accepted step its
/// place on the time line, the macroscopic measures per unit projected length L, the solver's
/// work and the thermal phase; for the run the time averages, identities and running averages.
/// Plain data (no Tpetra): the output writers of io/ read it.

#include <map>
#include <string>
#include <vector>

#include "thermal/thermal_step.hpp"

namespace slipscale::homogenization {

/// \brief Where a step lies on the time line and the load applied there.
struct StepPoint {
  int step = 0;           ///< accepted steps so far, this one included
  bool dragging = false;  ///< after the compression ramp
  double t = 0.0;         ///< time since the start (µs)
  double t_drag = 0.0;    ///< dragging time (µs; 0 during the ramp)
  double dt = 0.0;        ///< the step's length
  double pressure = 0.0;  ///< t̄_N applied
  double slip = 0.0;      ///< imposed slip distance v̄_T t_drag (µm)
};

/// \brief The macroscopic measures of one step, per unit projected length L.
struct StepMeasures {
  double t_T = 0.0;     ///< ⟨t∥⁽¹⁾⟩ from the reaction forces of the slave's outer face
  double k_m = 0.0;     ///< t̄_T / t̄_N (6.1)
  double F_fric = 0.0;  ///< ⟨𝓕⟩: frictional dissipation (power per length)
  double V1 = 0.0, V2 = 0.0;  ///< ⟨V⁽ˡ⁾⟩: bulk (viscous + damage) dissipation per length
  double He1 = 0.0, Hv1 = 0.0, He2 = 0.0, Hv2 = 0.0;  ///< heating terms (5.14) per length
  double contact_fraction = 0.0;                      ///< Σ_active w_A⁰ / Σ_A w_A⁰
  double max_penetration = 0.0;                       ///< max_A −g̃_A/w_A⁰ (µm)
  double normal_force = 0.0;  ///< Σ p_A w_A⁰ / L (= t̄_N at equilibrium)
  double contact_t_T = 0.0;   ///< Σ t_A w_A⁰ / L (friction traction carried by contact)
  /// Last-resort stabilization c (u − u_pred) (0: none): ‖f‖/‖f_ext‖ and the power
  /// f·(u − uₙ)/Δt per length.
  double stabilization_force = 0.0, stabilization_power = 0.0;
};

/// \brief The solvers' work in a step.
struct SolverStats {
  int newton_its = 0, linear_its = 0, augmentations = 0;
  int cutbacks = 0;                      ///< failed attempts since the previous accepted step
  double violation = 0.0;                ///< last augmented-Lagrangian constraint violation (µm)
  double penalty_factor = 1.0;           ///< growth of ε_N, ε_T the augmented Lagrangian needed
  double stabilization = 0.0;            ///< factor of the stabilization in use (0: none)
  double stabilization_stiffness = 0.0;  ///< its c
  std::vector<std::vector<double>> residual_norms;  ///< per Newton solve of the step
};

/// \brief One accepted time step.
struct SlidingStep {
  StepPoint point;
  StepMeasures measures;
  SolverStats solver;
  bool thermal = false;       ///< the thermal phase ran (the scene requests ϑ̄_c)
  thermal::ThermalStep heat;  ///< its results (thermal_phase.hpp conventions)
};

/// \brief Running averages from t₀ to the end of each T₀ of the window.
struct RunningAverages {
  std::vector<double> t_end_over_T0, k_m, k_d, gamma1, theta_c_macro;
};

/// \brief How much of the time line the run modeled (homogenization/steady_state.hpp), in µs of
/// dragging time.
struct TimeLineOutcome {
  double steady_tolerance = 0.0;  ///< averaging.steady_tolerance (0: the fixed window)
  std::string not_periodic;       ///< why the steady stop does not apply ("" if it does)
  bool steady = false;            ///< dragging stopped at a steady state
  double period = 0.0;            ///< the slip period L/v̄_T
  double dragged = 0.0;           ///< dragging time modeled
  double skipped = 0.0;           ///< dragging time of the scene's time line not modeled
  int skipped_steps = 0;          ///< its nominal steps
  double change = -1.0;           ///< the last period-to-period change checked (−1: none)
  std::string change_output;      ///< the output that changed most then
  double window_start = 0.0, window_duration = 0.0;  ///< the averages' window
};

/// \brief The run: its steps, the time averages over [t₀, t₀ + T_avg] of dragging time under
/// DESIGN.md §4's names, the identities, and how the run went.
struct SlidingResult {
  bool converged = false;
  bool interrupted = false;  ///< stopped by a signal after a checkpoint (not a failure)
  std::string message;       ///< why it stopped, when it did not converge
  std::vector<SlidingStep> steps;
  std::map<std::string, double> averages;
  std::map<std::string, double> identities;
  RunningAverages running;
  TimeLineOutcome time_line;
  std::map<std::string, double> timings;    ///< seconds per phase
  std::map<std::string, int> timing_calls;  ///< calls per phase (element assembly: evaluations)
  double wall_seconds = 0.0;
  long long num_dofs = 0;
  int num_segments = 0;
};

}  // namespace slipscale::homogenization
