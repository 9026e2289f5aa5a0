#pragma once
/// \file discretization.hpp
/// \brief Global numbering of the bodies' control points and dofs, the METIS element partition
/// and node ownership. No Tpetra here: every rank holds the (small, 2D) global mesh.

#include <vector>

#include "geometry/patch.hpp"

namespace slipscale::assembly {

/// \brief Element ids, node ids and dof ids of all bodies in one global numbering.
///
/// Global node = node offset of its body + control point index; two displacement dofs per node,
/// dof = 2 node + component (interleaved, as MueLu wants for 2 equations per node).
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
  int node(int b, int cp) const { return node_offset_[b] + cp; }

  /// \brief Rank that assembles each global element (METIS k-way on the face-adjacency graph).
  const std::vector<int>& element_rank() const { return element_rank_; }
  /// \brief Rank that owns each global node: the lowest rank among the elements touching it.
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
  std::vector<long long> owned_dofs_, overlap_dofs_;
};

}  // namespace slipscale::assembly
