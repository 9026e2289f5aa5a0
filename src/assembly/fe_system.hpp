#pragma once
/// \file fe_system.hpp
/// \brief Tpetra maps, the FE graph (built once) and matrix, and the mechanics assembly of all
/// bodies by Kokkos kernels summing in place into the FECrsMatrix.

#include <vector>

#include "assembly/body_material.hpp"
#include "assembly/body_quadrature.hpp"
#include "assembly/discretization.hpp"
#include "assembly/fe_graph.hpp"
#include "assembly/tpetra_types.hpp"

namespace slipscale::assembly {

/// \brief The field output's values at a body's quadrature points, (l, q[, k]).
struct PointFields {
  Kokkos::View<double***> x, u;           ///< deformed position, displacement
  Kokkos::View<double***> stress;         ///< Cauchy σ_xx, σ_yy, σ_xy, in-plane von Mises
  Kokkos::View<double**> viscous_strain;  ///< ½‖ln C_v‖
  Kokkos::View<double***> damage;         ///< Ξ_e, Ξ_v (0 without damage)
  Kokkos::View<double**> dissipation;     ///< 𝒱 + 𝒟 per reference volume
};

/// \brief Distributed linear-algebra objects of the mechanical problem.
class FESystem {
 public:
  /// \param coupled_dofs extra blocks of global dofs that couple all-to-all in the graph (the
  /// contact faces: with large sliding any slave dof may meet any master dof)
  FESystem(const Discretization& d, Teuchos::RCP<const Comm> comm, int points_per_direction = 0,
           const std::vector<std::vector<GO>>& coupled_dofs = {});

  const Discretization& discretization() const { return disc_; }
  Teuchos::RCP<const Comm> comm() const { return comm_; }
  Teuchos::RCP<const Map> owned_map() const { return fe_.owned_map; }
  Teuchos::RCP<const Map> overlap_map() const { return fe_.overlap_map; }
  Teuchos::RCP<FECrsMatrix> matrix() const { return fe_.matrix; }
  std::vector<BodyQuadrature>& quadrature() {
    ++generation_;  // the caller may change what an assembly reads
    return quad_;
  }
  const std::vector<BodyQuadrature>& quadrature() const { return quad_; }

  /// \brief Internal-minus-body force residual R(u) of every body (owned vector) and, when
  /// requested, the consistent (algorithmic) tangent (owned matrix, fill complete), for the
  /// time step of length dt from the committed state; u is owned. Every material point is
  /// updated into the trial state and the body integrals are recomputed.
  void assemble_mechanics(const std::vector<BodyMaterial>& materials, double dt, const Vector& u,
                          Vector& R, bool with_matrix);
  /// \brief Accept the step: trial state and u become the committed ones.
  void commit(const Vector& u);
  /// \brief Body integrals of the last assembly (summed over ranks).
  const std::vector<BodyIntegrals>& integrals() const { return integrals_; }
  /// \brief Committed history of body b's points, (l, q, k) with k < law.state_size(): only
  /// what the body models; empty when it keeps none.
  Kokkos::View<double***> committed_state(int b) const { return committed_[b]; }

  /// \brief Back to a checkpoint's committed state: u (owned) and each body's history
  /// (committed_state(b) flattened, empty for a body that keeps none). Throws
  /// std::runtime_error when a history does not fit this rank's points.
  void restore_committed(const Vector& u, const std::vector<std::vector<double>>& history,
                         const std::vector<BodyMaterial>& materials);
  /// \brief committed_state(b) flattened (l, q, k), host copy.
  std::vector<double> committed_values(int b) const;

  /// \brief Add a dense block K(rows, cols) and R(rows) (global dofs) into the owned matrix and
  /// residual, for the rows this rank owns (call after assemble_mechanics; replicated input).
  void add_block(const std::vector<GO>& dofs, const std::vector<double>& R,
                 const std::vector<double>& K, Vector& Rv, bool with_matrix);

  /// \brief Temperature at every quadrature point of body b, (l, q) in K, used by its material
  /// instead of the body's θ̄ (coupled variant, DESIGN.md §1.7); an empty view restores θ̄.
  void set_point_temperatures(int b, Kokkos::View<double**> theta) {
    point_theta_[b] = theta;
    ++generation_;
  }
  /// \brief Changes with every assembly and every change of what one reads (commit, restore,
  /// point temperatures, quadrature): equal generations, equal u and dt give equal results.
  unsigned long generation() const { return generation_; }
  /// \brief Dissipation density (viscous + damage, per reference volume) at every quadrature
  /// point of body b in the last assembly, (l, q).
  Kokkos::View<double**> point_dissipation(int b) const { return point_dissipation_[b]; }

  /// \brief The field output's values of body b at u for the step of length dt from the
  /// committed state (call before commit; fe_system_fields.cpp).
  PointFields point_fields(const std::vector<BodyMaterial>& materials, double dt, const Vector& u,
                           int b);

  /// \brief Owned-to-overlap import of a vector (e.g. for evaluation at quadrature points).
  void to_overlap(const Vector& owned, Vector& overlap) const;

 private:
  const Discretization& disc_;
  Teuchos::RCP<const Comm> comm_;
  std::vector<BodyQuadrature> quad_;
  FEGraph fe_;  // maps, graph, matrix, element rows and value offsets (2 dofs per node)
  Teuchos::RCP<const Import> importer_;
  Teuchos::RCP<const Export> exporter_;
  Teuchos::RCP<Vector> u_overlap_, r_overlap_, u_committed_overlap_;
  std::vector<Kokkos::View<double***>> committed_, trial_;
  std::vector<BodyIntegrals> integrals_;
  std::vector<Kokkos::View<double**>> point_theta_, point_dissipation_;
  unsigned long generation_ = 0;
};

}  // namespace slipscale::assembly
