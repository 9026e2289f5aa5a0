#pragma once
/// \file thermal_phase.hpp
/// \brief The thermal phase of the incrementally two-phase test (DESIGN.md §1.6 step 2; paper
/// §4.1–4.2, Fig. 2–3): stationary linear conduction on the frozen deformed configuration of a
/// converged mechanical step, thermal contact through the frozen contact pressure and active
/// set, the accompanying bar problem (ABP) and the original heterogeneous problem (OHP).
///
/// Sign conventions: y points from the master (below) to the slave (above). h̄ᶜ > 0 is heat
/// entering the slave through its outer face and leaving the master through its outer face,
/// i.e. flowing from the slave into the master across the interface; the contact jump is
/// ϑ_c = θ_slave − θ_master (> 0 for h̄ᶜ > 0) and the conducted flux hᶜ = k_c p_N^a ϑ_c.
/// ABP: flat bars of the samples' current mean heights H⁽ˡ⁾ = |Ω⁽ˡ⁾|/L in perfect contact, the
/// interface at θ̄⁽²⁾: θ_ABP⁽²⁾ = θ̄⁽²⁾ − h̄ᶜ H⁽²⁾/k⁽²⁾ on the master's outer face, θ_ABP⁽¹⁾ =
/// θ̄⁽²⁾ + h̄ᶜ H⁽¹⁾/k⁽¹⁾ on the slave's. OHP: the rough samples with θ = θ_ABP⁽²⁾ on the master's
/// outer face and h̄ᶜ into the slave's; ϑ⁽¹⁾ = θ_OHP⁽¹⁾ − θ_ABP⁽¹⁾ on the slave's outer face and
/// the macroscopic jump of the step ⟨ϑ⁽¹⁾⟩_e (4.1).

#include <Kokkos_Core.hpp>
#include <memory>
#include <vector>

#include "thermal/thermal_options.hpp"
#include "thermal/thermal_step.hpp"

namespace slipscale {
namespace assembly {
class FESystem;
}
namespace contact {
class MortarContact;
}
}  // namespace slipscale

#include "assembly/tpetra_types.hpp"

namespace slipscale::thermal {

class ThermalPhase {
 public:
  /// \param theta_bar θ̄⁽ˡ⁾ of the slave and master (K), theta0 θ₀ (K)
  ThermalPhase(assembly::FESystem& mech, const ThermalOptions& options,
               std::vector<double> theta_bar, double theta0);
  ~ThermalPhase();
  /// \brief Solve the ABP and the OHP on the configuration u with the contact's last pressures
  /// and active set (both frozen). Throws std::runtime_error naming the reason if the linear
  /// solve fails.
  ThermalStep solve(const Vector& u, const contact::MortarContact& contact);
  /// \brief The two-phase test with a transient thermal phase (option): one backward-Euler step
  /// of length dt (c₀) of the OHP from its last field (at first the last stationary one), no
  /// sources, nothing fed back; the ABP stays stationary (its flat bars carry h̄ᶜ steadily).
  ThermalStep solve_transient(const Vector& u, const contact::MortarContact& contact, double dt);
  /// \brief Coupled variant (DESIGN.md §1.7): one backward-Euler step of length dt of the
  /// transient conduction from the last temperatures (at first the last stationary field), same
  /// boundary conditions as the OHP, with the bulk dissipation of the last mechanical
  /// assembly and the frictional power of the committed contact step as heat sources, γ⁽¹⁾ of
  /// it on the slave and the rest on the master (through the mortar matrix). The energy balance
  /// then includes the sources and the stored heat.
  ThermalStep solve_coupled(const Vector& u, const contact::MortarContact& contact, double dt,
                            double gamma1);
  /// \brief The last temperatures at body b's quadrature points (for its material).
  Kokkos::View<double**> point_temperatures(int b);
  /// \brief Temperatures of the last OHP (owned nodes, K).
  const Vector& temperature() const;
  /// \brief The fields a transient or coupled phase continues from (this rank's values), for a
  /// checkpoint; restore_state takes them back.
  std::vector<double> save_state() const;
  void restore_state(const std::vector<double>& flat);
  /// \brief The owned node map of the temperature.
  Teuchos::RCP<const Map> node_map() const;

 private:
  ThermalStep solve_step(const Vector& u, const contact::MortarContact& contact, double dt,
                         double gamma1, bool with_sources);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slipscale::thermal
