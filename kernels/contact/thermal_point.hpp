#pragma once
/// \file thermal_point.hpp
/// \brief The thermal contact at one mortar integration point (DESIGN.md §1.5; paper (2.14),
/// (5.16)), device-callable: the point's contact pressure from the mechanical phase's own law
/// evaluated pointwise, and the functions that carry its conducted flux.
///
/// The mechanical contact acts on weighted gaps per slave control point A, p_A = ⟨λ_A − ε_N
/// g̃_A/w_A⁰⟩ (point_law.hpp). At an integration point x of the slave face the same law reads,
/// with g_N(x) the point's own normal gap and λ_h = Σ_A N_A λ_A the interpolated multipliers,
///   augmented Lagrangian:  p(x) = ⟨λ_h(x) − ε_N ⟨g_N(x) − δ⟩⁺⟩,
///   pure penalty (λ = 0):  p(x) = ε_N ⟨−g_N(x)⟩,
/// δ the augmented Lagrangian's tolerance (the gap it accepts as closed). Inside a contact spot
/// λ_h is the converged pressure and the gap closed to the tolerance, so p(x) = λ_h(x); beyond
/// the spot's edge the gap opens and p(x) vanishes once ε_N (g_N − δ) exceeds λ_h: the edge of
/// the conducting region is located within an element, from the point's own gap, and moves
/// continuously with the load. (The interpolated pressure Σ_A N_A p_A alone conducts over the
/// whole support of the last active control point's function, P + 1 spans wide, and the active
/// control points alone switch a whole weight w_A at a time.) The conducted flux
/// hᶜ = k_c p^a ϑ_c, ϑ_c = θ_s(x) − θ_m(ξ(x)), enters the slave through N_a and the master through
/// N̂_c at the closest point ξ(x): the same flux on both sides, so the heat leaving one body
/// enters the other exactly.

#include <Kokkos_Core.hpp>
#include <cmath>

#include "basis/bspline.hpp"

namespace slipscale::contact {

/// \brief One integration point: the slave span (knots, deformed control points), the master
/// span holding the point's closest point ξ (knots, deformed control points, images unwrapped),
/// and the normal multipliers of the slave span's control points.
template <int PS, int PM>
struct ThermalPointInput {
  const double* knots_s;  ///< 2PS local knots of the slave span
  const double* knots_m;  ///< 2PM local knots of the master span
  const double* X;        ///< slave then master control points (x, y): 2(PS + 1) + 2(PM + 1)
  double eta;             ///< slave parameter of the point
  double weight;          ///< Gauss weight times the parameter length of its segment
  double xi;              ///< the closest master point's parameter
  double lambda[PS + 1];  ///< λ_A of the slave span's control points
  double eps_n;           ///< ε_N in effect
  double tolerance;       ///< δ (augmented Lagrangian)
  bool penalty;           ///< pure penalty (λ = 0, no δ)
};

/// \brief What one point gives: the functions of both spans, the current arc length element, the
/// normal gap and the pointwise pressure.
template <int PS, int PM>
struct ThermalPointValues {
  double Ns[PS + 1], Nm[PM + 1];
  double dgamma = 0.0;
  double gap = 0.0;       ///< g_N = (x_s − x_m)·n_m
  double pressure = 0.0;  ///< p(x) of the point law above
};

template <int PS, int PM>
KOKKOS_INLINE_FUNCTION ThermalPointValues<PS, PM> thermal_point(
    const ThermalPointInput<PS, PM>& in) {
  ThermalPointValues<PS, PM> out;
  double dNs[PS + 1], dNm[PM + 1];
  basis::BSpline<PS>::eval(in.knots_s, in.eta, out.Ns, dNs);
  basis::BSpline<PM>::eval(in.knots_m, in.xi, out.Nm, dNm);
  double xs[2] = {0.0, 0.0}, ts[2] = {0.0, 0.0}, xm[2] = {0.0, 0.0}, tm[2] = {0.0, 0.0};
  double lambda = 0.0;
  for (int a = 0; a <= PS; ++a) {
    for (int i = 0; i < 2; ++i) {
      xs[i] += out.Ns[a] * in.X[2 * a + i];
      ts[i] += dNs[a] * in.X[2 * a + i];
    }
    lambda += out.Ns[a] * in.lambda[a];
  }
  const double* Xm = in.X + 2 * (PS + 1);
  for (int b = 0; b <= PM; ++b)
    for (int i = 0; i < 2; ++i) {
      xm[i] += out.Nm[b] * Xm[2 * b + i];
      tm[i] += dNm[b] * Xm[2 * b + i];
    }
  out.dgamma = in.weight * std::sqrt(ts[0] * ts[0] + ts[1] * ts[1]);
  const double tn = std::sqrt(tm[0] * tm[0] + tm[1] * tm[1]);
  // The master's normal (−t_y, t_x)/|t|, as in point_contact (mortar_gap.hpp).
  out.gap = ((xs[0] - xm[0]) * (-tm[1]) + (xs[1] - xm[1]) * tm[0]) / tn;
  const double open = out.gap > in.tolerance ? out.gap - in.tolerance : 0.0;
  const double p = in.penalty ? -in.eps_n * out.gap : lambda - in.eps_n * open;
  out.pressure = p > 0.0 ? p : 0.0;
  return out;
}

}  // namespace slipscale::contact
