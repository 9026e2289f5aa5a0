#pragma once
/// \file fe_system.hpp
/// \brief Tpetra maps, the FE graph (built once) and matrix, and the mechanics assembly of all
/// bodies by Kokkos kernels summing in place into the FECrsMatrix.

#include <vector>

#include "assembly/body_quadrature.hpp"
#include "assembly/discretization.hpp"
#include "assembly/tpetra_types.hpp"
#include "material/elastic_ogden.hpp"

namespace slipscale::assembly {

/// \brief Distributed linear-algebra objects of the mechanical problem.
class FESystem {
 public:
  FESystem(const Discretization& d, Teuchos::RCP<const Comm> comm, int points_per_direction = 0);

  const Discretization& discretization() const { return disc_; }
  Teuchos::RCP<const Comm> comm() const { return comm_; }
  Teuchos::RCP<const Map> owned_map() const { return owned_map_; }
  Teuchos::RCP<const Map> overlap_map() const { return overlap_map_; }
  Teuchos::RCP<FECrsMatrix> matrix() const { return matrix_; }
  std::vector<BodyQuadrature>& quadrature() { return quad_; }
  const std::vector<BodyQuadrature>& quadrature() const { return quad_; }

  /// \brief Internal-minus-body force residual R(u) of every body (owned vector) and, when K is
  /// requested, the consistent tangent (owned matrix, fill complete). u is owned.
  void assemble_mechanics(const std::vector<material::ElasticOgden>& materials, const Vector& u,
                          Vector& R, bool with_matrix);

  /// \brief Owned-to-overlap import of a vector (e.g. for evaluation at quadrature points).
  void to_overlap(const Vector& owned, Vector& overlap) const;

 private:
  const Discretization& disc_;
  Teuchos::RCP<const Comm> comm_;
  Teuchos::RCP<const Map> owned_map_, overlap_map_;
  Teuchos::RCP<FECrsGraph> graph_;
  Teuchos::RCP<FECrsMatrix> matrix_;
  Teuchos::RCP<const Import> importer_;
  Teuchos::RCP<const Export> exporter_;
  std::vector<BodyQuadrature> quad_;
  std::vector<Kokkos::View<LO**>> row_lids_;  // per body: (l, element dof)
  // Per body: (l, a nd + b) → position of element entry (a, b) in the values of the matrix
  // while it is filled (owned+shared rows): the scatter is one atomic add per entry.
  std::vector<Kokkos::View<size_t**>> value_offsets_;
  Teuchos::RCP<Vector> u_overlap_, r_overlap_;
};

}  // namespace slipscale::assembly
