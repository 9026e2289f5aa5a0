#include "assembly/element_colours.hpp"

#include <KokkosGraph_Distance2Color.hpp>
#include <KokkosKernels_Handle.hpp>
#include <stdexcept>
#include <string>

namespace slipscale::assembly {

namespace {

using HostRows = Kokkos::View<LO**, Kokkos::HostSpace>;
using HostInts = Kokkos::View<int*, Kokkos::HostSpace>;

/// KokkosGraph's serial bipartite row colouring of element → rows: colours 1, 2, … per element.
HostInts colour_rows(const HostRows& rl, LO num_rows, int& groups) {
  using Space = Kokkos::HostSpace::execution_space;
  using Handle =
      KokkosKernels::Experimental::KokkosKernelsHandle<int, int, double, Space, Kokkos::HostSpace,
                                                       Kokkos::HostSpace>;
  const int ne = static_cast<int>(rl.extent(0)), nd = static_cast<int>(rl.extent(1));
  HostInts row_map("slipscale::colour::row_map", ne + 1);
  HostInts entries("slipscale::colour::entries", ne * nd);
  for (int l = 0; l < ne; ++l) {
    row_map(l + 1) = (l + 1) * nd;
    for (int a = 0; a < nd; ++a) entries(l * nd + a) = rl(l, a);
  }
  Handle handle;
  handle.create_distance2_graph_coloring_handle(KokkosGraph::COLORING_D2_SERIAL);
  KokkosGraph::Experimental::bipartite_color_rows(&handle, ne, num_rows, row_map, entries);
  HostInts colour = handle.get_distance2_graph_coloring_handle()->get_vertex_colors();
  groups = handle.get_distance2_graph_coloring_handle()->get_num_colors();
  handle.destroy_distance2_graph_coloring_handle();
  for (int l = 0; l < ne; ++l)
    if (colour(l) < 1 || colour(l) > groups)
      throw std::logic_error("colour_elements: element " + std::to_string(l) + " has colour " +
                             std::to_string(colour(l)) + " of " + std::to_string(groups));
  return colour;
}

/// The check that the groups are what the scatter assumes: no row twice within a group.
void check_groups(const HostRows& rl, LO num_rows, const ElementColours& g, const HostInts& el) {
  std::vector<int> owner(num_rows, -1);
  for (int c = 0; c < g.groups(); ++c)
    for (int k = g.start[c]; k < g.start[c + 1]; ++k)
      for (size_t a = 0; a < rl.extent(1); ++a) {
        int& o = owner[rl(el(k), a)];
        if (o == c)
          throw std::logic_error("colour_elements: two elements of one group share a row");
        o = c;
      }
}

}  // namespace

ElementColours colour_elements(Kokkos::View<LO**> row_lids, LO num_rows) {
  const HostRows rl = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), row_lids);
  const int ne = static_cast<int>(rl.extent(0));
  ElementColours out;
  out.start = {0};
  if (ne == 0) return out;  // a rank without elements of this body
  int groups = 0;
  const HostInts colour = colour_rows(rl, num_rows, groups);
  out.start.assign(groups + 1, 0);
  for (int l = 0; l < ne; ++l) ++out.start[colour(l)];
  for (int c = 0; c < groups; ++c) out.start[c + 1] += out.start[c];
  HostInts grouped("slipscale::colour::elements", ne);
  std::vector<int> next(out.start.begin(), out.start.end() - 1);
  for (int l = 0; l < ne; ++l) grouped(next[colour(l) - 1]++) = l;
  check_groups(rl, num_rows, out, grouped);
  out.elements = Kokkos::View<int*>("slipscale::assembly::coloured_elements", ne);
  Kokkos::deep_copy(out.elements, grouped);
  return out;
}

}  // namespace slipscale::assembly
