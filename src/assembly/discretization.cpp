#include "assembly/discretization.hpp"

#include <metis.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace slipscale::assembly {

namespace {

/// METIS k-way partition of the element face-adjacency graph (periodic in x).
std::vector<int> partition_elements(const Discretization& d, int num_parts) {
  const int ne = d.num_elements();
  std::vector<int> part(ne, 0);
  if (num_parts == 1) return part;
  std::vector<idx_t> xadj(1, 0), adjncy;
  for (int e = 0; e < ne; ++e) {
    int b, ex, ey;
    d.element_location(e, b, ex, ey);
    const geometry::Patch& p = d.body(b);
    auto add = [&](int fx, int fy) {
      const int nb = d.element_offset(b) + p.element(((fx % p.nx()) + p.nx()) % p.nx(), fy);
      if (nb != e) adjncy.push_back(nb);
    };
    if (p.nx() > 1) add(ex - 1, ey), add(ex + 1, ey);
    if (ey > 0) add(ex, ey - 1);
    if (ey + 1 < p.ny()) add(ex, ey + 1);
    xadj.push_back(static_cast<idx_t>(adjncy.size()));
  }
  idx_t nvtxs = ne, ncon = 1, nparts = num_parts, objval = 0;
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 12345;  // deterministic
  std::vector<idx_t> mpart(ne);
  const int status =
      METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), nullptr, nullptr, nullptr,
                          &nparts, nullptr, nullptr, options, &objval, mpart.data());
  if (status != METIS_OK)
    throw std::runtime_error("partition_elements: METIS_PartGraphKway failed with status " +
                             std::to_string(status));
  std::copy(mpart.begin(), mpart.end(), part.begin());
  return part;
}

}  // namespace

Discretization::Discretization(std::vector<const geometry::Patch*> bodies, int num_ranks, int rank)
    : bodies_(std::move(bodies)) {
  node_offset_.push_back(0);
  element_offset_.push_back(0);
  for (const auto* p : bodies_) {
    node_offset_.push_back(node_offset_.back() + p->num_control_points());
    element_offset_.push_back(element_offset_.back() + p->num_elements());
  }
  if (num_elements() < num_ranks)
    throw std::invalid_argument("Discretization: fewer elements than MPI ranks");
  element_rank_ = partition_elements(*this, num_ranks);

  // Ownership on the natural numbering first (identity map while it is computed).
  global_of_natural_.resize(num_nodes());
  for (int n = 0; n < num_nodes(); ++n) global_of_natural_[n] = n;
  node_rank_.assign(num_nodes(), num_ranks);
  std::vector<int> nodes(25);
  std::vector<char> touched(num_nodes(), 0);
  for (int e = 0; e < num_elements(); ++e) {
    int b, ex, ey;
    element_location(e, b, ex, ey);
    const int n1 = body(b).degree() + 1;
    element_nodes(e, nodes.data());
    for (int k = 0; k < n1 * n1; ++k) {
      node_rank_[nodes[k]] = std::min(node_rank_[nodes[k]], element_rank_[e]);
      if (element_rank_[e] == rank) touched[nodes[k]] = 1;
    }
    if (element_rank_[e] == rank) my_elements_.push_back(e);
  }
  // Rank-contiguous renumbering.
  natural_of_global_.clear();
  for (int r = 0; r < num_ranks; ++r)
    for (int n = 0; n < num_nodes(); ++n)
      if (node_rank_[n] == r) natural_of_global_.push_back(n);
  for (int g = 0; g < num_nodes(); ++g) global_of_natural_[natural_of_global_[g]] = g;
  for (int n = 0; n < num_nodes(); ++n)
    if (node_rank_[n] == rank)
      for (int c = 0; c < 2; ++c) owned_dofs_.push_back(2LL * global_of_natural_[n] + c);
  overlap_dofs_ = owned_dofs_;
  for (int n = 0; n < num_nodes(); ++n)
    if (touched[n] && node_rank_[n] != rank)
      for (int c = 0; c < 2; ++c) overlap_dofs_.push_back(2LL * global_of_natural_[n] + c);
}

void Discretization::node_location(int node, int& b, int& cp) const {
  const int n = natural_of_global_[node];
  b = static_cast<int>(std::upper_bound(node_offset_.begin(), node_offset_.end(), n) -
                       node_offset_.begin()) -
      1;
  cp = n - node_offset_[b];
}

std::vector<long long> Discretization::face_nodes(int b, geometry::Face f) const {
  const geometry::Patch& p = body(b);
  std::vector<long long> nodes(p.num_cp_x());
  for (int i = 0; i < p.num_cp_x(); ++i) nodes[i] = node(b, p.face_cp(f, i));
  return nodes;
}

void Discretization::element_location(int e, int& b, int& ex, int& ey) const {
  b = static_cast<int>(std::upper_bound(element_offset_.begin(), element_offset_.end(), e) -
                       element_offset_.begin()) -
      1;
  const int local = e - element_offset_[b];
  ex = local % bodies_[b]->nx();
  ey = local / bodies_[b]->nx();
}

void Discretization::element_nodes(int e, int* out) const {
  int b, ex, ey;
  element_location(e, b, ex, ey);
  const geometry::Patch& p = *bodies_[b];
  p.element_control_points(ex, ey, out);
  const int n1 = p.degree() + 1;
  for (int k = 0; k < n1 * n1; ++k) out[k] = global_of_natural_[out[k] + node_offset_[b]];
}

std::vector<int> Discretization::stacked_dof_order() const {
  std::vector<int> order;
  order.reserve(num_dofs());
  for (int b = num_bodies() - 1; b >= 0; --b)  // the master (body 1) below the slave (body 0)
    for (int cp = node_offset_[b]; cp < node_offset_[b + 1]; ++cp)
      for (int i = 0; i < 2; ++i) order.push_back(2 * global_of_natural_[cp] + i);
  return order;
}

}  // namespace slipscale::assembly
