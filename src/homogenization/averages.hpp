#pragma once
/// \file averages.hpp
/// \brief The homogenized quantities of the sliding test (DESIGN.md §1.8; paper §3, §4.1,
/// §6): time averages (·)▽ over a window of dragging time, the friction coefficients k̄_m (6.1)
/// and k̄_d (6.2), the partitioning γ̄⁽ˡ⁾ (3.27) in both forms and its split (6.4), the
/// macroscopic temperature jump ϑ̄_c (4.1), the surface heat fluxes h̄⁽ˡ⁾ (3.26), the identities
/// that check them, and running averages. Plain arithmetic on the step records.

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "homogenization/sliding_record.hpp"

namespace slipscale::homogenization {

/// \brief γ⁽¹⁾ of DESIGN.md §1.5: the share of the frictional dissipation put onto the slave in
/// (2.11) (γ⁽²⁾ = 1 − γ⁽¹⁾ onto the master, (2.12)).
constexpr double gamma1_local = 0.5;

/// \brief What the averages need besides the steps (all times in µs).
struct AveragingSetup {
  double pressure = 1.0;  ///< t̄_N
  double velocity = 1.0;  ///< v̄_T
  double T0 = 1.0;        ///< T₀ (the running averages' interval)
  double start = 0.0;     ///< t₀ (dragging time)
  double duration = 0.0;  ///< T_avg
};

/// \brief Time averages over [t₀, t₀ + T_avg] under DESIGN.md §4's names (empty if no
/// dragging step lies in the window), the identities, and the running averages: fills
/// r.averages, r.identities and r.running from r.steps.
///
/// averages: k_m, k_d, F_bar, F_fric, V1, V2, He1, Hv1, He2, Hv2, contact_fraction,
/// max_penetration; gamma1, gamma2 with F̄ from the dissipations ((3.27)₂, their sum is 1 by
/// construction) and their split gamma1_F, gamma1_V, gamma2_F, gamma2_V (6.4);
/// gamma1_reactions, gamma2_reactions with F̄ = t̄_T v̄_T from the reactions ((3.27)₁, the paper's
/// Fig. 7(d)); thermal phase: theta_c_macro (ϑ̄_c, (4.1)), theta_c_micro (⟨ϑ_c⟩▽), contact_heat
/// (heat conducted across the contact), outflow (heat leaving the master's outer face), h1, h2
/// ((3.26): h̄⁽¹⁾ = h̄ᶜ + γ̄⁽¹⁾F̄, h̄⁽²⁾ = −h̄ᶜ + γ̄⁽²⁾F̄, h̄ᶜ as conducted).
///
/// identities: k_d_vs_k_m = (k̄_d − k̄_m)/k̄_m, (3.15): reactions against dissipations;
/// gamma_sum = γ̄⁽¹⁾ + γ̄⁽²⁾ in the reactions form (3.27)₁, = k̄_d/k̄_m, so 1 only where (3.15)
/// holds; h_sum_vs_F = (h̄⁽¹⁾ + h̄⁽²⁾ − F̄)/F̄ (3.25) with h̄ᶜ once as conducted across the contact
/// (mortar conductance) and once as leaving the master (reactions): the thermal phase's energy
/// balance, the dissipative parts cancelling by construction.
void average(const AveragingSetup& setup, SlidingResult& r);

/// \brief The averages of `average` (with γ̄ and h̄) over the dragging steps inside dragging
/// time [from, to]; empty if none lies there.
std::map<std::string, double> window_averages(const std::vector<SlidingStep>& steps,
                                              const AveragingSetup& setup, double from, double to);

/// \brief One column of series.csv: name, unit, meaning and how a step gives its value.
struct SeriesColumn {
  const char* name;
  const char* unit;
  const char* meaning;
  std::function<double(const SlidingStep&, const AveragingSetup&)> value;
  bool thermal = false;  ///< only when the thermal phase runs
};
/// \brief The columns of series.csv, in order (units of DESIGN.md §1.1; per projected length
/// L where a quantity is an integral over the sample).
const std::vector<SeriesColumn>& series_columns();

/// \brief The per-step quantities series.csv records, in column order (NaN where undefined:
/// k_m without pressure, k_d and γ before dragging).
std::vector<std::pair<std::string, double>> step_quantities(const SlidingStep& s,
                                                            const AveragingSetup& setup);

/// \brief The solvers' work over a run: Newton and linear totals, cutbacks, penalty growth,
/// stabilized steps and their work relative to the dissipated work.
struct SolverTotals {
  int steps = 0, newton_total = 0, newton_max = 0, linear_total = 0, cutbacks = 0;
  int penalty_grown_steps = 0, stabilized_steps = 0;
  double penalty_factor_max = 1.0;
  double stabilization_work_over_dissipation = 0.0;
};
SolverTotals solver_totals(const SlidingResult& r);

/// \brief Which averages a scene's outputs publish (DESIGN.md §1.9): friction always, γ̄ and h̄
/// with `partitioning`, the temperature jumps with the thermal phase.
std::map<std::string, double> published(const std::map<std::string, double>& averages,
                                        bool partitioning);

}  // namespace slipscale::homogenization
