#pragma once
/// \file thermal_system.hpp
/// \brief The thermal phase's linear system (DESIGN.md §1.6 step 2): one temperature dof per
/// control point (dof = global node), its own Tpetra maps, FE graph and matrix, the conduction
/// matrix of every body on a frozen deformed configuration assembled by a Kokkos kernel, and
/// dense blocks (thermal contact) summed in on the host.

#include <vector>

#include "assembly/fe_graph.hpp"
#include "assembly/fe_system.hpp"
#include "assembly/tpetra_types.hpp"

namespace slipscale::thermal {

class ThermalSystem {
 public:
  /// \param mech the mechanical system (its quadrature and displacement maps are reused)
  /// \param coupled_nodes a block of global nodes that couple all-to-all (the contact faces)
  ThermalSystem(const assembly::FESystem& mech, const std::vector<GO>& coupled_nodes);

  Teuchos::RCP<const Map> owned_map() const { return fe_.owned_map; }
  Teuchos::RCP<FECrsMatrix> matrix() const { return fe_.matrix; }

  /// \brief K = Σ_bodies ∫ k_b J C⁻¹∇N_A·∇N_B dV (+ ∫ c_b N_A N_B dV with c_b = c₀/Δt where
  /// positive) at the displacement u (mechanical owned vector): owned matrix, fill complete.
  /// Returns the current (deformed) area of every body, ∫ J dV (all ranks).
  std::vector<double> assemble(const Vector& u, const std::vector<double>& conductivity,
                               const std::vector<double>& capacity_over_dt);
  /// \brief Add a dense block K(nodes, nodes) (row-major, replicated input) into the owned rows.
  void add_block(const std::vector<GO>& nodes, const std::vector<double>& K);
  /// \brief Backward-Euler and volume-source load r_A = Σ_b ∫ N_A (c_b θ_old + s_b) dV (reference
  /// volume) into the owned vector r (overwritten); s_b: per quadrature point of body b (an
  /// empty view: none).
  void load(const Vector& theta_old, const std::vector<double>& capacity_over_dt,
            const std::vector<Kokkos::View<double**>>& source, Vector& r);
  /// \brief θ at every quadrature point of body b, (l, q), from nodal values (owned vector).
  Kokkos::View<double**> point_values(const Vector& theta, int b);
  /// \brief The volume average of θ over each body (reference volume), all ranks.
  std::vector<double> body_means(const Vector& theta);

 private:
  const assembly::FESystem& mech_;
  assembly::FEGraph fe_;  // node maps, graph, matrix; row_lids (l, A), offsets (l, A NB + B)
  std::vector<Kokkos::View<LO**>> disp_lids_;  // per body: (l, 2A + i) in the mech overlap map
  Teuchos::RCP<Vector> u_overlap_, t_overlap_, r_overlap_;
  Teuchos::RCP<const Import> importer_;
  Teuchos::RCP<const Export> exporter_;
};

}  // namespace slipscale::thermal
