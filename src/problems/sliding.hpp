#pragma once
/// \file sliding.hpp
/// \brief The purely mechanical micromechanical sliding test (DESIGN.md §1.3, §1.6 step 1, §1.8;
/// paper §3, §4.3, §6.1–6.2): compression ramp without slip, then dragging of the slave's outer
/// face at v̄_T over the periodically embedded master, with the macroscopic quantities of every
/// step and their time averages.

#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "assembly/tpetra_types.hpp"
#include "io/scene.hpp"
#include "thermal/thermal_step.hpp"

namespace slipscale::problems {

/// \brief One accepted time step: the macroscopic quantities per unit projected length L.
struct SlidingStep {
  int step = 0;
  bool dragging = false;
  double t = 0.0;         ///< time since the start (µs)
  double t_drag = 0.0;    ///< dragging time (µs; 0 during the ramp)
  double dt = 0.0;        ///< the step's length
  double pressure = 0.0;  ///< t̄_N applied
  double slip = 0.0;      ///< imposed slip distance v̄_T t_drag (µm)
  double t_T = 0.0;       ///< ⟨t∥⁽¹⁾⟩ from the reaction forces of the slave's outer face
  double k_m = 0.0;       ///< t̄_T / t̄_N (6.1)
  double F_fric = 0.0;    ///< ⟨𝓕⟩: frictional dissipation of the step (power per length)
  double V1 = 0.0, V2 = 0.0;  ///< ⟨V⁽ˡ⁾⟩: bulk (viscous + damage) dissipation per length
  double He1 = 0.0, Hv1 = 0.0, He2 = 0.0, Hv2 = 0.0;  ///< heating terms (5.14) per length
  double contact_fraction = 0.0;                      ///< Σ_active w_A⁰ / L
  double max_penetration = 0.0;                       ///< max_A −g̃_A/w_A⁰ (µm)
  double normal_force = 0.0;  ///< Σ p_A w_A⁰ / L (= t̄_N at equilibrium)
  double contact_t_T = 0.0;   ///< Σ t_A w_A⁰ / L (friction traction carried by contact)
  int newton_its = 0, linear_its = 0, augmentations = 0, cutbacks = 0;
  double violation = 0.0;       ///< last augmented-Lagrangian constraint violation (µm)
  double penalty_factor = 1.0;  ///< growth of ε_N, ε_T the augmented Lagrangian needed
  /// Last-resort stabilization c (u − u_pred) (0: none): its factor, c, ‖f‖/‖f_ext‖ and the
  /// power f·(u − uₙ)/Δt per length.
  double stabilization = 0.0, stabilization_stiffness = 0.0;
  double stabilization_force = 0.0, stabilization_power = 0.0;
  /// Thermal phase of the step (only when the scene requests ϑ̄_c; thermal_phase.hpp conventions).
  bool thermal = false;
  thermal::ThermalStep heat;
  std::vector<std::vector<double>> residual_norms;  ///< per Newton solve of the step
};

struct SlidingResult {
  bool converged = false;
  std::string message;
  std::vector<SlidingStep> steps;
  /// Time averages (·)▽ over [t₀, t₀ + T_avg] of dragging time, DESIGN.md §4 names.
  std::map<std::string, double> averages;
  std::map<std::string, double> identities;
  /// Running average of k̄_m and k̄_d from t₀ at the end of each T₀ of the window.
  std::vector<double> running_times, running_k_m, running_k_d;
  std::vector<double> running_jump, running_gamma1;  ///< ϑ̄_c (thermal phase only), γ̄⁽¹⁾
  std::map<std::string, double> timings;             ///< seconds per phase
  double wall_seconds = 0.0;
  long long num_dofs = 0;
  int num_segments = 0;
};

/// \brief Quantities of one step that enter the averages (DESIGN.md §1.8), as a row of
/// name → value (what series.csv writes).
std::vector<std::pair<std::string, double>> step_row(const SlidingStep& s, const io::Scene& scene);
/// \brief Time averages, identities and running averages of the steps (fills `r`).
void average(const io::Scene& scene, SlidingResult& r);

/// \brief Run the sliding test. A Newton or augmentation failure restores the step's start and
/// halves the step (at most scene.newton_max_cutbacks times in a row), then the run stops with
/// the reason, the steps done kept. `on_step` sees every accepted step as it completes.
SlidingResult run_sliding(const io::Scene& scene, Teuchos::RCP<const Comm> comm, std::ostream* log,
                          const std::function<void(const SlidingStep&)>& on_step = {});

}  // namespace slipscale::problems
