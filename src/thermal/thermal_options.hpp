#pragma once
/// \file thermal_options.hpp
/// \brief Parameters of the thermal phase (DESIGN.md §1.1, §1.5, §1.6; paper §4, §5.1, §5.2).

#include <Teuchos_ParameterList.hpp>

namespace slipscale::thermal {

struct ThermalOptions {
  double k_theta0 = 1.0;   ///< conductivity k_θ0 (µW/(µm·K)) at θ₀, both bodies
  double k_theta1 = 0.0;   ///< dk/dθ (µW/(µm·K²)): k = k_θ0 + k_θ1 (θ̄⁽ˡ⁾ − θ₀)
  double k_c = 10.0;       ///< contact conductance coefficient: hᶜ = k_c p_N^a ϑ_c
  double exponent = 1.0;   ///< a of p_N^a
  double heat_flux = 1.0;  ///< h̄ᶜ imposed on the slave's outer face (µW/µm²), into the slave
  /// The thermal contact: true (default), the nodal scheme (conductance per active slave
  /// control point on the mortar-weighted jump); false, Nitsche's method at the integration
  /// points in contact (nitsche_contact.hpp; issue 12, docs/verification/constriction.md).
  bool nodal_contact = true;
  /// c of Nitsche's s = c h_n/k; 0: 1/(8P²), half the bound 1/(4P²) that scenes may set
  /// (coercive below 1/P² on rectangular elements; nitsche_contact.hpp)
  double nitsche_stabilization = 0.0;
  Teuchos::ParameterList linear;  ///< LinearSolver parameters (a scene sets the type by size)
  /// Coupled variant (DESIGN.md §1.7): backward-Euler transient conduction with the bulk and
  /// frictional dissipation as sources, the temperatures fed back into the materials.
  bool coupled = false;
  /// Two-phase test with a transient (c₀, backward Euler) instead of a stationary thermal phase.
  bool transient = false;
  double c0 = 1.74;  ///< heat capacity per reference volume (MPa/K = pJ/(µm³K))
  /// Self-consistent temperature jump (paper §4.3): > 0 makes θ̄⁽¹⁾ = θ̄⁽²⁾ + ϑ̄_c by whole runs
  /// repeated from ϑ̄_c = 0 until ϑ̄_c changes by less than this (K); 0: θ̄⁽¹⁾ as given.
  double self_consistent_tolerance = 0.0;
  int self_consistent_iterations = 10;  ///< the most runs of that iteration
};

/// \brief The scene's name of the thermal mode (`thermal.mode`).
inline const char* mode_name(const ThermalOptions& o) {
  return o.coupled ? "coupled" : o.transient ? "two_phase_transient" : "two_phase";
}

}  // namespace slipscale::thermal
