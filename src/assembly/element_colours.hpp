#pragma once
/// \file element_colours.hpp
/// \brief A body's elements grouped so that no two elements of a group share a matrix row
/// (KokkosGraph's bipartite row colouring of the element → rows graph, its serial algorithm:
/// the same groups whatever the thread count). An assembly kernel scatters one group after
/// another with plain additions: no atomics, and every matrix entry sums its elements' terms in
/// one fixed order, so the assembled system does not depend on the number of threads.

#include <Kokkos_Core.hpp>
#include <vector>

#include "assembly/tpetra_types.hpp"

namespace slipscale::assembly {

struct ElementColours {
  Kokkos::View<int*> elements;  ///< element ids, group by group, ascending within a group
  std::vector<int> start;       ///< group c holds elements[start[c], start[c + 1])
  int groups() const { return static_cast<int>(start.size()) - 1; }
};

/// \brief Colour the elements of row_lids (l, a) → local row of element dof a; num_rows bounds
/// the row ids.
ElementColours colour_elements(Kokkos::View<LO**> row_lids, LO num_rows);

}  // namespace slipscale::assembly
