#pragma once
/// \file patch.hpp
/// \brief One body of the sample: a tensor-product B-spline patch, periodic in x, clamped in y.

#include <array>
#include <vector>

#include "geometry/face.hpp"
#include "geometry/fourier_profile.hpp"
#include "geometry/knot_vector.hpp"

namespace slipscale::geometry {

/// \brief Where a face of a patch lies: y = offset + profile(x).
struct FaceShape {
  FourierProfile profile;
  double offset = 0.0;
};

/// \brief Control-point geometry and connectivity of one body (DESIGN.md §1.2).
///
/// Parameters (ξ, η) ∈ [0, L) × [0, 1]. The map is x = ξ (the periodic direction is the
/// identity, so every periodic image is a shift by L) and y = Σ_A N_A(ξ, η) Y_A. The boundary
/// rows of control points interpolate the face profiles at the Greville abscissae; interior rows
/// blend linearly, so y(ξ, η) = S₀(ξ)(1 − η) + S₁(ξ) η exactly (linear reproduction in η).
class Patch {
 public:
  Patch(int degree, int nx, int ny, double length, const FaceShape& bottom, const FaceShape& top);

  int degree() const { return kx_.degree(); }
  int nx() const { return kx_.num_spans(); }
  int ny() const { return ky_.num_spans(); }
  int num_elements() const { return nx() * ny(); }
  double length() const { return kx_.extent(); }
  const KnotVector& kx() const { return kx_; }
  const KnotVector& ky() const { return ky_; }

  int num_cp_x() const { return kx_.num_basis(); }
  int num_cp_y() const { return ky_.num_basis(); }
  int num_control_points() const { return num_cp_x() * num_cp_y(); }
  /// \brief Control point (i, j), with i wrapped periodically.
  int cp(int i, int j) const { return kx_.wrap(i) + num_cp_x() * j; }
  int cp_i(int A) const { return A % num_cp_x(); }
  int cp_j(int A) const { return A / num_cp_x(); }
  double cp_y(int A) const { return y_[A]; }
  /// \brief The control row j of a face (0 at the bottom, num_cp_y() − 1 at the top).
  int face_row(Face f) const { return f == Face::bottom ? 0 : num_cp_y() - 1; }
  /// \brief Control point i (wrapped) of the row of face f.
  int face_cp(Face f, int i) const { return cp(i, face_row(f)); }
  /// \brief Representative coordinates of control point A (Greville x, control y), e.g. for
  /// MueLu aggregation.
  std::array<double, 2> cp_coordinates(int A) const;
  /// \brief The (P+1)² control points of element (ex, ey), basis order A = a + (P+1) b.
  void element_control_points(int ex, int ey, int* out) const;
  /// \brief Element index ex + nx ey.
  int element(int ex, int ey) const { return ex + nx() * ey; }

  /// \brief Geometry at parameters (ξ, η): y and the Jacobian entries ∂y/∂ξ, ∂y/∂η.
  struct Point {
    double x, y, y_xi, y_eta;
  };
  Point map(double xi, double eta) const;

  /// \brief Interpolate a periodic function at the Greville abscissae of the x direction:
  /// control values c with Σ_i N_i(g_k) c_i = f(g_k).
  std::vector<double> interpolate_periodic(const std::vector<double>& values_at_greville) const;

 private:
  KnotVector kx_, ky_;
  std::vector<double> y_;  // control point y, index i + nx j
};

/// \brief Evaluate the P+1 non-zero basis functions of direction `kv` at t; returns the span.
int evaluate_basis(const KnotVector& kv, double t, double* N, double* dN);

}  // namespace slipscale::geometry
