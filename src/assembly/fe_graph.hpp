#pragma once
/// \file fe_graph.hpp
/// \brief The distributed sparse structure of a finite-element system with a fixed number of
/// dofs per control point (2 for the displacements, 1 for the temperatures): owned and
/// owned+shared maps, the FE graph built once per run, its matrix, and per body the local rows
/// and value offsets of every element-matrix entry and the elements in groups that share no
/// row, so that an assembly kernel scatters an element matrix group by group, one plain add per
/// entry, into the matrix refilled in place.

#include <vector>

#include "assembly/body_quadrature.hpp"
#include "assembly/element_colours.hpp"
#include "assembly/graph_offsets.hpp"
#include "assembly/tpetra_types.hpp"

namespace slipscale::assembly {

struct FEGraph {
  Teuchos::RCP<const Map> owned_map, overlap_map;
  Teuchos::RCP<FECrsGraph> graph;
  Teuchos::RCP<FECrsMatrix> matrix;
  /// Per body: (l, a) → row of element dof a (dof = dofs_per_node · node(l, a / dofs_per_node)
  /// + a % dofs_per_node) in the owned+shared map.
  std::vector<Kokkos::View<LO**>> row_lids;
  /// Per body: where element entry (a, b) (index a nd + b) goes in the values of the matrix
  /// while it is filled (owned+shared rows), as runs of consecutive entries and values.
  std::vector<ValueRuns> value_runs;
  /// Per body: its elements in groups that share no row (element_colours.hpp).
  std::vector<ElementColours> colours;
};

/// \brief Build the maps (following the discretization's dof ownership: node n owned ⇔ its
/// displacement dofs owned), the graph of every element's dofs coupled with each other and of
/// every block in `coupled` coupled all-to-all (the contact faces: with large sliding any slave
/// dof may meet any master dof), the matrix and the element offsets. `who` names the caller in
/// errors.
FEGraph build_fe_graph(const Discretization& d, const std::vector<BodyQuadrature>& quadrature,
                       int dofs_per_node, const std::vector<std::vector<GO>>& coupled,
                       Teuchos::RCP<const Comm> comm, const char* who);

}  // namespace slipscale::assembly
