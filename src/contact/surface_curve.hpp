#pragma once
/// \file surface_curve.hpp
/// \brief A deformed contact face of a patch as a periodic B-spline curve, its periodic images,
/// and closest-point projection onto it (DESIGN.md §1.2 large sliding, §1.5).

#include <array>
#include <vector>

#include "geometry/patch.hpp"

namespace slipscale::contact {

/// \brief x(ξ) = ξ + Σ_i N_i(ξ) u_x,i, y(ξ) = Σ_i N_i(ξ) (Y_i + u_y,i) over the face's control
/// row, for every real ξ: x(ξ + kL) = x(ξ) + kL, y(ξ + kL) = y(ξ) — the curve and all its
/// periodic images, so a slave point that has slid any distance finds the master beneath it.
class SurfaceCurve {
 public:
  /// \param ux, uy displacements of the face's control points (index i of the row)
  SurfaceCurve(const geometry::Patch& patch, geometry::Face face, const std::vector<double>& ux,
               const std::vector<double>& uy);

  struct Point {
    double x, y;    ///< position
    double tx, ty;  ///< tangent dx/dξ
  };
  Point eval(double xi) const;
  /// \brief The P+1 non-zero basis functions at ξ and the face control points they belong to.
  int basis(double xi, int* index, double* N) const;
  double length() const { return kv_.extent(); }
  int degree() const { return kv_.degree(); }
  int num_spans() const { return kv_.num_spans(); }
  /// \brief Knot ξ_k = k h (all images: any integer k).
  double knot(long k) const { return k * kv_.span_width(); }

  /// \brief Closest point of the curve (any image) to p, by Gauss–Newton on
  /// (c(ξ) − p)·c′(ξ) = 0 from the best of a sampling of the image nearest p. Returns ξ in the
  /// image that contains it (not wrapped), the signed distance along the left normal
  /// n = (−t_y, t_x)/|t| (positive above a curve running in +x), and whether it converged.
  struct Projection {
    double xi;
    double distance;
    std::array<double, 2> normal;
    bool converged;
  };
  Projection project(double px, double py) const;
  /// \brief The same by Newton from the parameter guess ξ₀ (no sampling); falls back to the
  /// sampled search when that does not converge.
  Projection project(double px, double py, double xi0) const;
  /// \brief The closest point: Newton from ξ₀, unless a sample of the curve is closer than
  /// where it converged (a local, not the global, closest point: a point over a valley of the
  /// curve deeper than its radius of curvature has one on each flank, and which one Newton
  /// finds from a guess can change between nearby points), then the sampled search. The
  /// mortar gap integrates g_N over each slave function's support, far points included, so a
  /// local closest point there made the weighted gap jump (bilateral-swapped's point 6: g̃/w⁰
  /// from −1e-4 to 0.07 µm between two iterates 1e-2 of a Newton step apart).
  Projection project_closest(double px, double py, double xi0) const;
  /// \brief Parameter ξ near ξ₀ where the curve crosses the line through p normal to the
  /// direction d: (x(ξ) − p)·d = 0 (Newton); converged false if it does not.
  Projection cross_normal_line(double px, double py, double dx, double dy, double xi0) const;

 private:
  Projection newton(double px, double py, double xi) const;
  /// The parameter of the sample nearest p (each sample at its image nearest p) and its
  /// squared distance.
  double nearest_sample(double px, double py, double& distance2) const;
  /// The same over the samples of one period of ξ around px.
  double window_sample(double px, double py, double& distance2) const;
  /// Whether a sample at its image nearest p lies closer than √distance2 (nearest_sample's
  /// answer to that question), scanning only the spans whose samples' bounding box, at its
  /// images, comes that close.
  bool sample_closer(double px, double py, double distance2) const;
  /// Squared distance from p to sample k at its image nearest p (that image's index, in L).
  double image_distance2(int k, double px, double py, double& image) const;
  /// The closest point near ξ: golden-section search within a sample spacing, then Newton.
  Projection refine(double px, double py, double xi) const;
  geometry::KnotVector kv_;
  std::vector<double> cx_, cy_;  // u_x,i and Y_i + u_y,i
  /// The sampling of project(px, py): the curve at ξ_s = s L/ns, s = 0 … ns − 1, 8 points per
  /// span (the other images by the period), computed by the first such call (curves that are
  /// only projected onto from a guess never need it; host code, one thread per curve).
  void sample() const;
  mutable std::vector<double> sample_x_, sample_y_;
  mutable std::vector<std::array<double, 4>> span_box_;  // x₀, x₁, y₀, y₁ of each span's samples
};

}  // namespace slipscale::contact
