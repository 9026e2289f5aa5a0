#pragma once
/// \file knot_vector.hpp
/// \brief Uniform periodic and open (clamped) knot vectors of a B-spline patch direction.

#include <vector>

namespace slipscale::geometry {

/// \brief One parametric direction of a patch: uniform spans of width h on [0, extent].
///
/// Periodic: n spans and n basis functions; span e is [e h, (e+1) h] and carries the functions
/// e-P .. e (mod n). Open: P+1 repeated end knots, n spans and n+P functions; span e carries
/// e .. e+P. Both store the 2P local knots of every span, the input of basis::BSpline<P>.
class KnotVector {
 public:
  KnotVector(int degree, int num_spans, double extent, bool periodic);

  int degree() const { return degree_; }
  int num_spans() const { return num_spans_; }
  int num_basis() const { return periodic_ ? num_spans_ : num_spans_ + degree_; }
  bool periodic() const { return periodic_; }
  double extent() const { return extent_; }
  double span_width() const { return extent_ / num_spans_; }
  /// \brief Start of span e in the parameter domain.
  double span_begin(int e) const { return e * span_width(); }
  /// \brief Global index (before periodic wrapping) of the first function on span e.
  int first_basis(int e) const { return periodic_ ? e - degree_ : e; }
  /// \brief Index of basis function i in [0, num_basis) after periodic wrapping.
  int wrap(int i) const;
  /// \brief The 2P local knots of span e (basis::BSpline<P>::eval input).
  const double* span_knots(int e) const { return &local_knots_[2 * degree_ * e]; }
  /// \brief Greville abscissa of basis function i (periodic: in [0, extent) up to wrapping).
  double greville(int i) const;
  /// \brief Span that contains parameter t (periodic: t wrapped into [0, extent)).
  int find_span(double t) const;

 private:
  int degree_;
  int num_spans_;
  double extent_;
  bool periodic_;
  std::vector<double> local_knots_;  // 2P per span
};

}  // namespace slipscale::geometry
