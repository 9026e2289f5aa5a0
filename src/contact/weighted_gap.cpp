#include "contact/weighted_gap.hpp"

#include <cmath>
#include <stdexcept>

#include "basis/quadrature.hpp"

namespace slipscale::contact {

WeightedGaps weighted_gaps(const SurfaceCurve& slave, const SurfaceCurve& master,
                           const std::vector<MortarSegment>& segments, int gauss_points) {
  WeightedGaps out;
  out.gap.assign(slave.num_spans(), 0.0);  // periodic face: one control point per span
  out.weight.assign(slave.num_spans(), 0.0);
  int idx[5];
  double N[5];
  for (const MortarSegment& g : segments) {
    const double len = g.eta1 - g.eta0;
    for (int q = 0; q < gauss_points; ++q) {
      double t, w;
      basis::gauss_legendre(gauss_points, q, t, w);
      const double eta = g.eta0 + t * len;
      const auto s = slave.eval(eta);
      const auto pr = master.project(s.x, s.y);
      if (!pr.converged)
        throw std::runtime_error("weighted_gaps: projection onto the master did not converge");
      const double dgamma = w * len * std::sqrt(s.tx * s.tx + s.ty * s.ty);
      const int n = slave.basis(eta, idx, N);
      for (int a = 0; a < n; ++a) {
        out.gap[idx[a]] += N[a] * pr.distance * dgamma;
        out.weight[idx[a]] += N[a] * dgamma;
      }
    }
  }
  return out;
}

}  // namespace slipscale::contact
