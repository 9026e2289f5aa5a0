#include "contact/mortar_segments.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slipscale::contact {

std::vector<double> master_knot_crossings(const SurfaceCurve& slave, const SurfaceCurve& master) {
  const double L = slave.length();
  const double hs = L / slave.num_spans(), hm = master.length() / master.num_spans();
  std::vector<double> cuts;
  // The master knots that can face the slave period: x range of the slave with a margin.
  double xmin = 1e300, xmax = -1e300;
  for (int k = 0; k <= 4 * slave.num_spans(); ++k) {
    const double x = slave.eval(0.25 * k * hs).x;
    xmin = std::min(xmin, x), xmax = std::max(xmax, x);
  }
  const long k0 = static_cast<long>(std::floor((xmin - 2 * hm) / hm)) - master.degree();
  const long k1 = static_cast<long>(std::ceil((xmax + 2 * hm) / hm)) + master.degree();
  bool first = true;
  double offset = 0.0;  // η − x of the last knot's closest slave point
  for (long k = k0; k <= k1; ++k) {
    // Consistent with the integrand's closest-point gap: a slave point's closest master point
    // is the knot where the slave crosses the master's normal line there (not at the slave's
    // closest point to the knot), so the integrand is smooth within a segment. The closest
    // slave point starts that search: sampled for the first knot, then Newton from the last
    // knot's offset, checked against the samples (project_closest).
    const auto m = master.eval(master.knot(k));
    const auto near =
        first ? slave.project(m.x, m.y) : slave.project_closest(m.x, m.y, m.x + offset);
    if (!near.converged) continue;
    first = false;
    offset = near.xi - m.x;
    const auto pr = slave.cross_normal_line(m.x, m.y, m.tx, m.ty, near.xi);
    if (!pr.converged) continue;
    if (pr.xi > 0.0 && pr.xi < L) cuts.push_back(pr.xi);
  }
  return cuts;
}

std::vector<MortarSegment> mortar_segments(const SurfaceCurve& slave, const SurfaceCurve& master,
                                           const std::vector<double>& extra_cuts) {
  const double L = slave.length();
  const double hs = L / slave.num_spans(), hm = master.length() / master.num_spans();
  std::vector<double> cuts = master_knot_crossings(slave, master);
  for (int k = 0; k <= slave.num_spans(); ++k) cuts.push_back(slave.knot(k));
  for (double c : extra_cuts)
    if (c > 0.0 && c < L) cuts.push_back(c);
  std::sort(cuts.begin(), cuts.end());
  std::vector<double> unique;
  for (double c : cuts)
    if (unique.empty() || c - unique.back() > 1e-12 * hs) unique.push_back(c);
  std::vector<MortarSegment> segs;
  double offset = 0.0;  // ξ − x of the last midpoint's closest point
  for (size_t i = 0; i + 1 < unique.size(); ++i) {
    MortarSegment s;
    s.eta0 = unique[i];
    s.eta1 = unique[i + 1];
    s.slave_span =
        std::min(slave.num_spans() - 1, static_cast<int>(std::floor(0.5 * (s.eta0 + s.eta1) / hs)));
    const auto mid = slave.eval(0.5 * (s.eta0 + s.eta1));
    // The global closest point: sampled for the first segment, then Newton from the last
    // midpoint's offset ξ − x, checked against the samples (project_closest): the same point
    // without a golden-section refinement per segment.
    const auto pr = i == 0 ? master.project(mid.x, mid.y)
                           : master.project_closest(mid.x, mid.y, mid.x + offset);
    if (!pr.converged)
      throw std::runtime_error("mortar_segments: projection onto the master did not converge");
    offset = pr.xi - mid.x;
    s.master_span = static_cast<long>(std::floor(pr.xi / hm));
    s.xi_mid = pr.xi;
    segs.push_back(s);
  }
  return segs;
}

}  // namespace slipscale::contact
