#include "contact/surface_curve.hpp"

#include <cmath>
#include <stdexcept>

namespace slipscale::contact {

SurfaceCurve::SurfaceCurve(const geometry::Patch& patch, Side side, const std::vector<double>& ux,
                           const std::vector<double>& uy)
    : kv_(patch.kx()) {
  const int n = patch.num_cp_x();
  if (static_cast<int>(ux.size()) != n || static_cast<int>(uy.size()) != n)
    throw std::invalid_argument("SurfaceCurve: one displacement per control point of the face");
  const int j = side == Side::bottom ? 0 : patch.num_cp_y() - 1;
  cx_ = ux;
  cy_.resize(n);
  for (int i = 0; i < n; ++i) cy_[i] = patch.cp_y(patch.cp(i, j)) + uy[i];
}

SurfaceCurve::Point SurfaceCurve::eval(double xi) const {
  double N[5], dN[5];
  const int e = geometry::evaluate_basis(kv_, xi, N, dN);
  Point p{xi, 0.0, 1.0, 0.0};  // x = ξ + Σ N u_x: the identity part carries the image shift
  for (int a = 0; a <= kv_.degree(); ++a) {
    const int i = kv_.wrap(kv_.first_basis(e) + a);
    p.x += N[a] * cx_[i];
    p.tx += dN[a] * cx_[i];
    p.y += N[a] * cy_[i];
    p.ty += dN[a] * cy_[i];
  }
  return p;
}

int SurfaceCurve::basis(double xi, int* index, double* N) const {
  double dN[5];
  const int e = geometry::evaluate_basis(kv_, xi, N, dN);
  for (int a = 0; a <= kv_.degree(); ++a) index[a] = kv_.wrap(kv_.first_basis(e) + a);
  return kv_.degree() + 1;
}

SurfaceCurve::Projection SurfaceCurve::project(double px, double py) const {
  const double L = length(), h = kv_.span_width();
  // Sample one period around px (x(ξ) is ξ plus a bounded periodic displacement).
  const int ns = 8 * num_spans();
  double best = 1e300, xi = px;
  for (int s = 0; s <= ns; ++s) {
    const double t = px - 0.5 * L + s * (L / ns);
    const Point c = eval(t);
    const double d2 = (c.x - px) * (c.x - px) + (c.y - py) * (c.y - py);
    if (d2 < best) best = d2, xi = t;
  }
  Projection out{xi, 0.0, {0.0, 1.0}, false};
  for (int it = 0; it < 50; ++it) {
    const Point c = eval(xi);
    const double rx = c.x - px, ry = c.y - py;
    const double tt = c.tx * c.tx + c.ty * c.ty;
    double step = (rx * c.tx + ry * c.ty) / tt;
    step = std::max(-h, std::min(h, step));  // stay near the sampled basin
    xi -= step;
    if (std::abs(step) < 1e-14 * std::max(1.0, std::abs(xi))) {
      out.converged = true;
      break;
    }
  }
  const Point c = eval(xi);
  const double tn = std::sqrt(c.tx * c.tx + c.ty * c.ty);
  out.xi = xi;
  out.normal = {-c.ty / tn, c.tx / tn};
  out.distance = (px - c.x) * out.normal[0] + (py - c.y) * out.normal[1];
  return out;
}

}  // namespace slipscale::contact
