#pragma once
/// \file thermal_step.hpp
/// \brief The results of one thermal-phase solve (conventions: thermal_phase.hpp). No Tpetra
/// here, so the sliding test's step records can hold it.

namespace slipscale::thermal {

/// \brief What one thermal solve delivers (per unit projected length L where it is a flux).
struct ThermalStep {
  double jump = 0.0;  ///< ⟨ϑ⁽¹⁾⟩_e = ⟨θ_OHP⁽¹⁾ − θ_ABP⁽¹⁾⟩_e on the slave's outer face
  double contact_jump = 0.0;  ///< ⟨ϑ_c⟩: mean θ_s − θ_m over the active contact (mortar)
  double contact_heat = 0.0;  ///< Σ_A hᶜ_A w_A / L: heat conducted across the interface
  double outflow = 0.0;       ///< heat leaving the master's outer face / L (reactions)
  double balance = 0.0;       ///< (outflow − h̄ᶜ)/h̄ᶜ: energy balance of the solve
  double theta_abp_slave = 0.0;   ///< θ_ABP⁽¹⁾ (K)
  double theta_abp_master = 0.0;  ///< θ_ABP⁽²⁾ (K)
  double contact_fraction = 0.0;  ///< conducting share of the slave's current arc length
  double sources = 0.0;           ///< coupled: bulk + frictional heat sources per length
  double storage = 0.0;  ///< coupled: rate of stored heat ∫ c₀ (θ − θₙ)/Δt dV per length
  double mean_slave = 0.0, mean_master = 0.0;  ///< volume-averaged temperatures (K)
  int linear_iterations = 0;
};

}  // namespace slipscale::thermal
