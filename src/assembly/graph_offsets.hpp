#pragma once
/// \file graph_offsets.hpp
/// \brief Position of an entry in a local CRS graph, found once per run, so that assembly
/// kernels scatter element matrices by value offset (one atomic add per entry).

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

}  // namespace slipscale::assembly
