#include "geometry/knot_vector.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace slipscale::geometry {

KnotVector::KnotVector(int degree, int num_spans, double extent, bool periodic)
    : degree_(degree), num_spans_(num_spans), extent_(extent), periodic_(periodic) {
  if (degree < 1 || degree > 4)
    throw std::invalid_argument("KnotVector: degree " + std::to_string(degree) +
                                " not in {1,2,3,4}");
  if (num_spans < 1 || (periodic && num_spans < degree + 1))
    throw std::invalid_argument("KnotVector: " + std::to_string(num_spans) +
                                " spans; a periodic direction needs at least degree+1");
  if (!(extent > 0.0)) throw std::invalid_argument("KnotVector: extent must be positive");
  const double h = span_width();
  // Full knot t_k for the k of the local index range of each span.
  auto knot = [&](int k) {
    if (periodic_) return k * h;
    // Open: t_0..t_P = 0, t_{P+i} = i h, t_{P+n}..t_{2P+n} = extent.
    const int i = k - degree_;
    if (i <= 0) return 0.0;
    if (i >= num_spans_) return extent_;
    return i * h;
  };
  local_knots_.resize(2 * degree_ * num_spans_);
  for (int e = 0; e < num_spans_; ++e) {
    // Span e is [t_s, t_{s+1}] with s = e (periodic) or s = e + P (open).
    const int s = periodic_ ? e : e + degree_;
    for (int k = 0; k < 2 * degree_; ++k)
      local_knots_[2 * degree_ * e + k] = knot(s - degree_ + 1 + k);
  }
}

int KnotVector::wrap(int i) const {
  if (!periodic_) return i;
  const int n = num_spans_;
  return ((i % n) + n) % n;
}

double KnotVector::greville(int i) const {
  const double h = span_width();
  if (periodic_) return (i + 0.5 * (degree_ + 1)) * h;
  // Average of the P knots t_{i+1} .. t_{i+P} of the open vector.
  double g = 0.0;
  for (int k = i + 1; k <= i + degree_; ++k) {
    const int j = k - degree_;
    g += j <= 0 ? 0.0 : (j >= num_spans_ ? extent_ : j * h);
  }
  return g / degree_;
}

int KnotVector::find_span(double t) const {
  if (periodic_) t -= extent_ * std::floor(t / extent_);
  int e = static_cast<int>(std::floor(t / span_width()));
  if (e < 0) e = 0;
  if (e >= num_spans_) e = num_spans_ - 1;
  return e;
}

}  // namespace slipscale::geometry
