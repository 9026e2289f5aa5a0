#include "assembly/fe_graph.hpp"

#include <limits>
#include <string>

#include "assembly/graph_offsets.hpp"

namespace slipscale::assembly {

namespace {

/// A device view holding v.
template <class T>
Kokkos::View<T*> to_view(const char* label, const std::vector<T>& v) {
  Kokkos::View<T*> out(std::string(label), v.size());
  auto h = Kokkos::create_mirror_view(out);
  for (size_t i = 0; i < v.size(); ++i) h(i) = v[i];
  Kokkos::deep_copy(out, h);
  return out;
}

/// Global dof a of element l of a body (dofs_per_node dofs per node, interleaved).
template <class Nodes>
GO element_dof(const Nodes& nodes, int l, int a, int dpn) {
  return dpn * GO(nodes(l, a / dpn)) + a % dpn;
}

Teuchos::RCP<FECrsGraph> element_graph(const std::vector<BodyQuadrature>& quad, int dpn,
                                       const std::vector<std::vector<GO>>& coupled,
                                       Teuchos::RCP<const Map> owned,
                                       Teuchos::RCP<const Map> overlap) {
  size_t max_row = 0;
  for (const auto& q : quad) {
    const size_t w = dpn * (2 * q.degree + 1);
    max_row = std::max(max_row, w * w);
  }
  for (const auto& block : coupled) max_row += block.size();
  auto graph = Teuchos::rcp(new FECrsGraph(owned, overlap, max_row));
  graph->beginAssembly();
  for (const auto& block : coupled)
    for (GO r : block)
      if (owned->isNodeGlobalElement(r)) graph->insertGlobalIndices(r, block.size(), block.data());
  for (const auto& q : quad) {
    auto nodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q.nodes);
    std::vector<GO> dofs(dpn * q.num_basis);
    for (int l = 0; l < q.num_elements(); ++l) {
      for (size_t a = 0; a < dofs.size(); ++a) dofs[a] = element_dof(nodes, l, a, dpn);
      for (GO r : dofs) graph->insertGlobalIndices(r, dofs.size(), dofs.data());
    }
  }
  graph->endAssembly();
  return graph;
}

/// A body's element rows in the owned+shared map (returned) and its element entries' value
/// runs (into g.value_runs) in the local graph of the matrix in its fill state.
template <class LocalGraph>
Kokkos::View<LO**> body_rows_and_runs(const BodyQuadrature& q, int dpn, const LocalGraph& graph,
                                      FEGraph& g, const char* who) {
  TEUCHOS_TEST_FOR_EXCEPTION(graph.entries.extent(0) >= std::numeric_limits<unsigned>::max(),
                             std::length_error,
                             who << ": too many matrix entries for 32-bit value offsets");
  const int nd = dpn * q.num_basis;
  auto colmap = g.graph->getColMap();
  Kokkos::View<LO**> rl("slipscale::assembly::row_lids", q.num_elements(), nd);
  auto rh = Kokkos::create_mirror_view(rl);
  auto nodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q.nodes);
  std::vector<LO> cols(nd);
  std::vector<int> first(q.num_elements() + 1, 0);
  std::vector<unsigned> offset, entry, length;
  for (int l = 0; l < q.num_elements(); ++l) {
    for (int a = 0; a < nd; ++a) {
      const GO dof = element_dof(nodes, l, a, dpn);
      rh(l, a) = g.overlap_map->getLocalElement(dof);
      cols[a] = colmap->getLocalElement(dof);
    }
    for (int a = 0; a < nd; ++a)
      for (int b = 0; b < nd; ++b) {
        const auto o = static_cast<unsigned>(entry_offset(graph, rh(l, a), cols[b], who));
        if (b > 0 && o == offset.back() + length.back()) {  // the run goes on
          ++length.back();
        } else {
          offset.push_back(o);
          entry.push_back(static_cast<unsigned>(a * nd + b));
          length.push_back(1);
        }
      }
    first[l + 1] = static_cast<int>(offset.size());
  }
  Kokkos::deep_copy(rl, rh);
  g.value_runs.push_back({to_view("slipscale::assembly::run_first", first),
                          to_view("slipscale::assembly::run_offset", offset),
                          to_view("slipscale::assembly::run_entry", entry),
                          to_view("slipscale::assembly::run_length", length)});
  return rl;
}

}  // namespace

FEGraph build_fe_graph(const Discretization& d, const std::vector<BodyQuadrature>& quad, int dpn,
                       const std::vector<std::vector<GO>>& coupled, Teuchos::RCP<const Comm> comm,
                       const char* who) {
  using Teuchos::rcp;
  const Tpetra::global_size_t invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  auto ids = [dpn](const std::vector<long long>& dofs) {
    std::vector<GO> out;
    for (long long dof : dofs)
      if (dof % 2 == 0)
        for (int i = 0; i < dpn; ++i) out.push_back(dpn * GO(dof / 2) + i);
    return out;
  };
  const std::vector<GO> owned = ids(d.owned_dofs()), overlap = ids(d.owned_and_shared_dofs());
  FEGraph g;
  g.owned_map = rcp(new Map(invalid, owned.data(), owned.size(), 0, comm));
  g.overlap_map = rcp(new Map(invalid, overlap.data(), overlap.size(), 0, comm));
  g.graph = element_graph(quad, dpn, coupled, g.owned_map, g.overlap_map);
  g.matrix = rcp(new FECrsMatrix(g.graph));
  // Rows and value runs of every element entry, found once in the local graph of the matrix
  // in its fill state (owned+shared rows).
  g.matrix->beginAssembly();
  {
    auto local = g.matrix->getLocalMatrixHost();
    for (const auto& q : quad) {
      const Kokkos::View<LO**> rl = body_rows_and_runs(q, dpn, local.graph, g, who);
      g.row_lids.push_back(rl);
      g.colours.push_back(
          colour_elements(rl, static_cast<LO>(g.overlap_map->getNodeNumElements())));
    }
  }
  g.matrix->endAssembly();
  return g;
}

}  // namespace slipscale::assembly
