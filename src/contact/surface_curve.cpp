#include "contact/surface_curve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "basis/bspline.hpp"
#include "basis/degree_dispatch.hpp"

namespace slipscale::contact {

SurfaceCurve::SurfaceCurve(const geometry::Patch& patch, geometry::Face face,
                           const std::vector<double>& ux, const std::vector<double>& uy)
    : kv_(patch.kx()) {
  const int n = patch.num_cp_x();
  if (static_cast<int>(ux.size()) != n || static_cast<int>(uy.size()) != n)
    throw std::invalid_argument("SurfaceCurve: one displacement per control point of the face");
  cx_ = ux;
  cy_.resize(n);
  for (int i = 0; i < n; ++i) cy_[i] = patch.cp_y(patch.face_cp(face, i)) + uy[i];
}

void SurfaceCurve::sample() const {
  const int ns = 8 * num_spans();
  sample_x_.resize(ns);
  sample_y_.resize(ns);
  for (int s = 0; s < ns; ++s) {
    const Point c = eval(s * length() / ns);
    sample_x_[s] = c.x;
    sample_y_[s] = c.y;
  }
  span_box_.assign(num_spans(), {1e300, -1e300, 1e300, -1e300});
  for (int s = 0; s < ns; ++s) {
    auto& b = span_box_[s / 8];
    b[0] = std::min(b[0], sample_x_[s]), b[1] = std::max(b[1], sample_x_[s]);
    b[2] = std::min(b[2], sample_y_[s]), b[3] = std::max(b[3], sample_y_[s]);
  }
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
  // The best sample of one period of ξ around px, refined (as before 2026-12-24: where x(ξ) − ξ
  // stays within half a period of 0 that sample is the global one's). Where the face has moved
  // along x by more than half a period the window holds only part of the curve facing p
  // (bilateral-swapped's master, 6 µm in a 10 µm sample) and the refined point can be a local
  // minimum: if any sample at its image nearest p is closer, the refinement from that sample.
  double window = 0.0, nearest = 0.0;
  const Projection p = refine(px, py, window_sample(px, py, window));
  const double xi = nearest_sample(px, py, nearest);
  if (!(nearest < p.distance * p.distance)) return p;
  const Projection q = refine(px, py, xi);
  return std::abs(q.distance) < std::abs(p.distance) ? q : p;
}

SurfaceCurve::Projection SurfaceCurve::refine(double px, double py, double xi) const {
  // Golden-section search on the squared distance within a sample spacing of xi (robust where
  // Newton is not: far points near a center of curvature), then Newton.
  const double ds = length() / (8 * num_spans());
  auto d2 = [&](double t) {
    const Point c = eval(t);
    return (c.x - px) * (c.x - px) + (c.y - py) * (c.y - py);
  };
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = xi - ds, b = xi + ds;
  double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = d2(x1), f2 = d2(x2);
  auto bracket = [&](double width) {
    while (b - a > width) {
      if (f1 < f2)
        b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = d2(x1);
      else
        a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = d2(x2);
    }
    return 0.5 * (a + b);
  };
  // Within 1e-4 of a sample spacing Newton converges quadratically to the bracketed minimum
  // (a few steps, against some 30 more golden sections to round-off).
  Projection p = newton(px, py, bracket(1e-4 * ds));
  if (!p.converged) {  // a degenerate minimum: the bracketed one is as good as it gets
    xi = bracket(1e-10 * std::max(1.0, std::abs(xi)));
    p = newton(px, py, xi);
    p.xi = xi;
    const Point c = eval(xi);
    const double tn = std::sqrt(c.tx * c.tx + c.ty * c.ty);
    p.normal = {-c.ty / tn, c.tx / tn};
    p.distance = (px - c.x) * p.normal[0] + (py - c.y) * p.normal[1];
    p.converged = true;
  }
  return p;
}

double SurfaceCurve::window_sample(double px, double py, double& distance2) const {
  if (sample_x_.empty()) sample();
  const int ns = static_cast<int>(sample_x_.size());
  const double L = length(), ds = L / ns;
  double xi = px;
  distance2 = 1e300;
  const long s0 = static_cast<long>(std::ceil((px - 0.5 * L) / ds));
  for (long s = s0; s <= s0 + ns; ++s) {
    const long image = s >= 0 ? s / ns : -((-s + ns - 1) / ns);  // floor(s / ns)
    const long k = s - image * ns;
    const double dx = sample_x_[k] + image * L - px, dy = sample_y_[k] - py;
    const double d = dx * dx + dy * dy;
    if (d < distance2) distance2 = d, xi = s * ds;
  }
  return xi;
}

double SurfaceCurve::nearest_sample(double px, double py, double& distance2) const {
  if (sample_x_.empty()) sample();
  const int ns = static_cast<int>(sample_x_.size());
  const double L = length(), ds = L / ns;
  double xi = px;
  distance2 = 1e300;
  for (int k = 0; k < ns; ++k) {
    double image;
    const double d = image_distance2(k, px, py, image);
    if (d < distance2) distance2 = d, xi = k * ds + image * L;
  }
  return xi;
}

double SurfaceCurve::image_distance2(int k, double px, double py, double& image) const {
  // Sample k at its image nearest px: x(ξ + jL) = x(ξ) + jL, and y does not depend on j.
  const double L = length();
  image = std::floor((px - sample_x_[k]) / L + 0.5);
  const double dx = sample_x_[k] + image * L - px, dy = sample_y_[k] - py;
  return dx * dx + dy * dy;
}

bool SurfaceCurve::sample_closer(double px, double py, double distance2) const {
  if (sample_x_.empty()) sample();
  const double L = length();
  for (int j = 0; j < num_spans(); ++j) {
    const auto& b = span_box_[j];
    // x-distance from px to the box's x-interval at its images [x₀ + kL, x₁ + kL].
    const double w = b[1] - b[0], t = px - b[0] - L * std::floor((px - b[0]) / L);  // [0, L)
    const double dx = w >= L || t <= w ? 0.0 : std::min(t - w, L - t);
    const double dy = std::max(0.0, std::max(b[2] - py, py - b[3]));
    // A lower bound of the span's samples' distances (a margin for its round-off).
    if (dx * dx + dy * dy > distance2 * (1.0 + 1e-9)) continue;
    double image;
    for (int k = 8 * j; k < 8 * j + 8; ++k)
      if (image_distance2(k, px, py, image) < distance2) return true;
  }
  return false;
}

SurfaceCurve::Projection SurfaceCurve::project(double px, double py, double xi0) const {
  const Projection p = newton(px, py, xi0);
  return p.converged ? p : project(px, py);
}

SurfaceCurve::Projection SurfaceCurve::project_closest(double px, double py, double xi0) const {
  const Projection p = newton(px, py, xi0);
  if (!p.converged) return project(px, py);
  if (!sample_closer(px, py, p.distance * p.distance)) return p;
  const Projection g = project(px, py);
  return g.converged && std::abs(g.distance) < std::abs(p.distance) ? g : p;
}

SurfaceCurve::Projection SurfaceCurve::cross_normal_line(double px, double py, double dx, double dy,
                                                         double xi) const {
  const double h = kv_.span_width();
  Projection out{xi, 0.0, {0.0, 1.0}, false};
  for (int it = 0; it < 60; ++it) {
    const Point c = eval(xi);
    const double f = (c.x - px) * dx + (c.y - py) * dy, df = c.tx * dx + c.ty * dy;
    if (df == 0.0) return out;
    double step = std::max(-h, std::min(h, f / df));
    xi -= step;
    if (std::abs(step) < 1e-14 * std::max(1.0, std::abs(xi))) {
      out.converged = true;
      break;
    }
  }
  out.xi = xi;
  return out;
}

SurfaceCurve::Projection SurfaceCurve::newton(double px, double py, double xi) const {
  const double h = kv_.span_width();
  Projection out{xi, 0.0, {0.0, 1.0}, false};
  for (int it = 0; it < 60; ++it) {
    // Newton on f(ξ) = (c − p)·c′ with f′ = c′·c′ + (c − p)·c″ (Gauss–Newton where f′ ≤ 0).
    double N[5], dN[5], d2N[5];
    const int e = kv_.find_span(xi);
    const double xl = xi - kv_.extent() * std::floor(xi / kv_.extent());
    basis::with_degree(kv_.degree(), [&](auto p) {
      basis::bspline_second_derivatives<decltype(p)::value>(kv_.span_knots(e), xl, N, dN, d2N);
    });
    double c[2] = {xi, 0.0}, dc[2] = {1.0, 0.0}, d2c[2] = {0.0, 0.0};
    for (int a = 0; a <= kv_.degree(); ++a) {
      const int i = kv_.wrap(kv_.first_basis(e) + a);
      c[0] += N[a] * cx_[i], dc[0] += dN[a] * cx_[i], d2c[0] += d2N[a] * cx_[i];
      c[1] += N[a] * cy_[i], dc[1] += dN[a] * cy_[i], d2c[1] += d2N[a] * cy_[i];
    }
    const double rx = c[0] - px, ry = c[1] - py;
    const double tt = dc[0] * dc[0] + dc[1] * dc[1];
    const double f = rx * dc[0] + ry * dc[1];
    const double df = tt + rx * d2c[0] + ry * d2c[1];
    double step = f / (df > 0.1 * tt ? df : tt);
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
