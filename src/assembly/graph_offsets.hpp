#pragma once
/// \file graph_offsets.hpp
/// \brief Position of an entry in a local CRS graph, found once per run, and the runs of an
/// element matrix's entries that lie side by side in the matrix values (ValueRuns), so that
/// assembly kernels scatter element matrices by value offset.

#include <Kokkos_Core.hpp>
#include <Teuchos_TestForException.hpp>
#include <cstddef>
#include <stdexcept>

namespace slipscale::assembly {

/// \brief Offset of (row, col) in the values of the local graph g; throws (naming `who`) if the
/// entry is not in the graph.
template <class LocalGraph, class Ordinal>
std::size_t entry_offset(const LocalGraph& g, Ordinal row, Ordinal col, const char* who) {
  const std::size_t begin = g.row_map(row), end = g.row_map(row + 1);
  std::size_t k = begin;
  while (k < end && g.entries(k) != col) ++k;
  TEUCHOS_TEST_FOR_EXCEPTION(k == end, std::logic_error,
                             who << ": element entry missing from the FE graph");
  return k;
}

/// \brief Per element, its matrix entries (row-major, e = a nd + b) as runs of consecutive
/// entries whose value offsets are consecutive too: entries [entry(r), entry(r) + length(r))
/// go to values [offset(r), offset(r) + length(r)), runs first(l) … first(l + 1) − 1 of
/// element l. Within an element row the columns of a row of control points are consecutive
/// dofs, so a quartic element's 2500 entries form about 320 runs (the default scene: 42750
/// runs for 337500 entries a body, periodic wraps included): the scatter reads an eighth of the
/// offsets and adds contiguous blocks, with the same sums, entry by entry, as one offset each.
struct ValueRuns {
  Kokkos::View<int*> first;
  Kokkos::View<unsigned*> offset, entry, length;

  template <class Values>
  KOKKOS_INLINE_FUNCTION void scatter(int l, const Values& values, const double* Ke) const {
    for (int r = first(l); r < first(l + 1); ++r) {
      double* v = &values(offset(r));
      const double* k = Ke + entry(r);
      for (unsigned t = 0; t < length(r); ++t) v[t] += k[t];
    }
  }
};

}  // namespace slipscale::assembly
