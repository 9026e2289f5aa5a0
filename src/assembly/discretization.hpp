#pragma once
/// \file discretization.hpp
/// \brief Global numbering of the bodies' control points and dofs, the METIS element partition
/// and node ownership. No Tpetra here: every rank holds the (small, 2D) global mesh.

#include <vector>

#include "geometry/patch.hpp"

namespace slipscale::assembly {

/// \brief Element ids, node ids and dof ids of all bodies in one global numbering.
///
/// Nodes are numbered rank by rank (each rank's owned nodes contiguous, in natural order
/// inside a rank), so every Tpetra map is contiguous; the natural index of a node is its body's
/// node offset + control point index, and results compared across rank counts go through it.
/// Two displacement dofs per node, dof = 2 node + component (interleaved, as MueLu wants for
/// 2 equations per node).
class Discretization {
 public:
  /// \param bodies patches (not owned; must outlive this object)
  /// \param num_ranks, rank the communicator's size and this process's rank
  Discretization(std::vector<const geometry::Patch*> bodies, int num_ranks, int rank);

  int num_bodies() const { return static_cast<int>(bodies_.size()); }
  const geometry::Patch& body(int b) const { return *bodies_[b]; }
  int node_offset(int b) const { return node_offset_[b]; }
  int element_offset(int b) const { return element_offset_[b]; }
  int num_nodes() const { return node_offset_.back(); }
  int num_elements() const { return element_offset_.back(); }
  int num_dofs() const { return 2 * num_nodes(); }
  /// \brief Global (rank-contiguous) node of control point cp of body b.
  int node(int b, int cp) const { return global_of_natural_[node_offset_[b] + cp]; }
  /// \brief Natural index (body node offset + control point) of a global node.
  int natural(int node) const { return natural_of_global_[node]; }
  /// \brief Body and control point of a global node.
  void node_location(int node, int& b, int& cp) const;
  /// \brief The global dofs row by row through the stack (new → old): the master's control rows
  /// from its outer face up to its contact face, then the slave's from its contact face up to
  /// its outer face, i.e. the bodies' natural orders, master first. Each row couples only with
  /// the P rows either side and the contact faces end up adjacent, so the band is about
  /// (P + 1) rows wide (the banded LU's candidate, solvers::LinearSolver::set_band_ordering).
  std::vector<int> stacked_dof_order() const;
  /// \brief Global nodes of the control row of face f of body b, in control-point order i.
  std::vector<long long> face_nodes(int b, geometry::Face f) const;

  /// \brief Rank that assembles each global element (METIS k-way on the face-adjacency graph).
  const std::vector<int>& element_rank() const { return element_rank_; }
  /// \brief Rank that owns each node (natural index): the lowest rank among its elements.
  const std::vector<int>& node_rank() const { return node_rank_; }
  /// \brief This rank's elements (global ids, ascending).
  const std::vector<int>& my_elements() const { return my_elements_; }
  /// \brief This rank's owned dofs (ascending) and owned followed by shared dofs.
  const std::vector<long long>& owned_dofs() const { return owned_dofs_; }
  const std::vector<long long>& owned_and_shared_dofs() const { return overlap_dofs_; }
  /// \brief (body, ex, ey) of a global element.
  void element_location(int e, int& b, int& ex, int& ey) const;
  /// \brief Global nodes of a global element in the body's local basis order.
  void element_nodes(int e, int* out) const;

 private:
  std::vector<const geometry::Patch*> bodies_;
  std::vector<int> node_offset_, element_offset_;
  std::vector<int> element_rank_, node_rank_, my_elements_;
  std::vector<int> global_of_natural_, natural_of_global_;
  std::vector<long long> owned_dofs_, overlap_dofs_;
};

}  // namespace slipscale::assembly
