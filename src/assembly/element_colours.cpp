#include "assembly/element_colours.hpp"

#include <KokkosGraph_Distance2Color.hpp>
#include <KokkosKernels_Handle.hpp>
#include <stdexcept>
#include <string>

namespace slipscale::assembly {

ElementColours colour_elements(Kokkos::View<LO**> row_lids, LO num_rows) {
  using Space = Kokkos::HostSpace::execution_space;
  using Handle =
      KokkosKernels::Experimental::KokkosKernelsHandle<int, int, double, Space, Kokkos::HostSpace,
                                                       Kokkos::HostSpace>;
  auto rl = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), row_lids);
  const int ne = static_cast<int>(rl.extent(0)), nd = static_cast<int>(rl.extent(1));
  ElementColours out;
  out.start = {0};
  if (ne == 0) return out;  // a rank without elements of this body
  Kokkos::View<int*, Kokkos::HostSpace> row_map("slipscale::colour::row_map", ne + 1);
  Kokkos::View<int*, Kokkos::HostSpace> entries("slipscale::colour::entries", ne * nd);
  for (int l = 0; l < ne; ++l) {
    row_map(l + 1) = (l + 1) * nd;
    for (int a = 0; a < nd; ++a) entries(l * nd + a) = rl(l, a);
  }
  Handle handle;
  handle.create_distance2_graph_coloring_handle(KokkosGraph::COLORING_D2_SERIAL);
  KokkosGraph::Experimental::bipartite_color_rows(&handle, ne, num_rows, row_map, entries);
  auto colour = handle.get_distance2_graph_coloring_handle()->get_vertex_colors();  // 1, 2, ...
  const int groups = handle.get_distance2_graph_coloring_handle()->get_num_colors();
  handle.destroy_distance2_graph_coloring_handle();
  out.start.assign(groups + 1, 0);
  for (int l = 0; l < ne; ++l) {
    if (colour(l) < 1 || colour(l) > groups)
      throw std::logic_error("colour_elements: element " + std::to_string(l) + " has colour " +
                             std::to_string(colour(l)) + " of " + std::to_string(groups));
    ++out.start[colour(l)];
  }
  for (int c = 0; c < groups; ++c) out.start[c + 1] += out.start[c];
  auto grouped = Kokkos::View<int*, Kokkos::HostSpace>("slipscale::colour::elements", ne);
  std::vector<int> next(out.start.begin(), out.start.end() - 1);
  for (int l = 0; l < ne; ++l) grouped(next[colour(l) - 1]++) = l;
  std::vector<int> owner(num_rows, -1);  // the check: no row twice within a group
  for (int c = 0; c < groups; ++c)
    for (int k = out.start[c]; k < out.start[c + 1]; ++k)
      for (int a = 0; a < nd; ++a) {
        int& o = owner[rl(grouped(k), a)];
        if (o == c)
          throw std::logic_error("colour_elements: two elements of one group share a row");
        o = c;
      }
  out.elements = Kokkos::View<int*>("slipscale::assembly::coloured_elements", ne);
  Kokkos::deep_copy(out.elements, grouped);
  return out;
}

}  // namespace slipscale::assembly
