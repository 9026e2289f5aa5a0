#pragma once
/// \file mortar_gap.hpp
/// \brief Mortar segment integrand of the weighted normal gap and the weighted slip increment
/// (DESIGN.md §1.5; paper §2.2, §5.2), device-callable and templated on the scalar so that
/// Sacado differentiates it with respect to the control points of the slave and master spans
/// (consistent linearization of the contact terms).

#include <Kokkos_Macros.hpp>
#include <Sacado.hpp>
#include <cmath>
#include <type_traits>

#include "basis/bspline.hpp"
#include "basis/quadrature.hpp"

namespace slipscale::contact {

/// Most Gauss points per segment (the Gauss–Legendre rules available).
constexpr int max_segment_points = 8;

/// \brief One mortar segment [η₀, η₁] of a slave span facing one master span: the local knots of
/// both spans and their deformed control points (absolute coordinates, periodic images unwrapped).
template <int PS, int PM, class T>
struct SegmentInput {
  const double* knots_s;  ///< 2PS local knots of the slave span
  const double* knots_m;  ///< 2PM local knots of the master span
  T xs[PS + 1][2];
  T xm[PM + 1][2];
  double eta0, eta1;
  double xi_guess;  ///< start of the projection onto the master span
  /// Per Gauss point starts of the projection (e.g. the host's converged closest points); null:
  /// xi_guess for all.
  const double* xi_start = nullptr;
  /// Master parameter ξₙ of each Gauss point's slave material point at the start of the step
  /// (closest point in the configuration of tₙ); null: no slip wanted.
  const double* xi_old = nullptr;
};

/// \brief One integration point of the slave face: the slave span and the master span that
/// holds the point's closest master point, with their deformed control points.
template <int PS, int PM, class T>
struct PointInput {
  const double* knots_s;  ///< 2PS local knots of the slave span
  const double* knots_m;  ///< 2PM local knots of the master span
  T xs[PS + 1][2];
  T xm[PM + 1][2];
  double eta;       ///< slave parameter of the point
  double weight;    ///< Gauss weight times the parameter length of its segment
  double xi_start;  ///< start of the closest-point iteration (ideally the solution)
  bool with_slip = false;
  double xi_old = 0.0;  ///< master parameter ξₙ of the material point at the step start
};

/// \brief Adds the point's contributions to, for the PS+1 slave functions of its span,
///   gap[a]    += N_a g_N dΓ,   g_N = (x_s − x_m)·n_m at the closest master point ξ,
///   slip[a]   += N_a (ξ − ξₙ) ‖∂x_m/∂ξ‖ dΓ   (only with_slip),
///   weight[a] += N_a dΓ.
/// The slip is the relative tangential motion of the slave material point over the step,
/// measured in the master's convective coordinate: invariant under rigid motions of the pair
/// (frame-indifferent), zero for a rigid motion of both bodies together.
/// The projection converges in double (Newton with the exact second derivative, Gauss–Newton
/// where the curvature term dominates), then Newton steps in T at the solution carry the
/// derivatives of ξ: one step gives dξ/dx exactly (all the gap needs to second order: g_N is
/// stationary in ξ at the closest point), a second gives d²ξ exactly (the Newton map has zero
/// ξ-derivative at its fixed point), which the slip needs. Returns false if the projection does
/// not converge.
template <int PS, int PM, class T>
KOKKOS_INLINE_FUNCTION bool point_contact(const PointInput<PS, PM, T>& in, T gap[PS + 1],
                                          T slip[PS + 1], T weight[PS + 1]) {
  using std::sqrt;
  auto val = [](const T& v) { return Sacado::ScalarValue<T>::eval(v); };
  double Ns[PS + 1], dNs[PS + 1];
  basis::BSpline<PS>::eval(in.knots_s, in.eta, Ns, dNs);
  T p[2] = {0.0, 0.0}, dp[2] = {0.0, 0.0};
  for (int a = 0; a <= PS; ++a)
    for (int i = 0; i < 2; ++i) {
      p[i] += Ns[a] * in.xs[a][i];
      dp[i] += dNs[a] * in.xs[a][i];
    }
  const T dgamma = in.weight * sqrt(dp[0] * dp[0] + dp[1] * dp[1]);
  // f(ξ) = (c(ξ) − p)·c′(ξ) = 0, f′ = c′·c′ + (c − p)·c″ at a double ξ (control points and p
  // in double or, for T = double, in T).
  auto master = [&](double xi, const auto& xm, const auto* pt, auto* c, auto* dc, auto& f,
                    auto& df) {
    double Nm[PM + 1], dNm[PM + 1], d2Nm[PM + 1];
    basis::bspline_second_derivatives<PM>(in.knots_m, xi, Nm, dNm, d2Nm);
    std::decay_t<decltype(c[0])> d2c[2];
    for (int i = 0; i < 2; ++i) {
      c[i] = 0.0, dc[i] = 0.0, d2c[i] = 0.0;
      for (int b = 0; b <= PM; ++b) {
        c[i] += Nm[b] * xm[b][i];
        dc[i] += dNm[b] * xm[b][i];
        d2c[i] += d2Nm[b] * xm[b][i];
      }
    }
    f = (c[0] - pt[0]) * dc[0] + (c[1] - pt[1]) * dc[1];
    df = dc[0] * dc[0] + dc[1] * dc[1] + (c[0] - pt[0]) * d2c[0] + (c[1] - pt[1]) * d2c[1];
  };
  // The closest point in double (values only), then Newton steps in T.
  double xmv[PM + 1][2], pv[2] = {val(p[0]), val(p[1])};
  for (int b = 0; b <= PM; ++b) xmv[b][0] = val(in.xm[b][0]), xmv[b][1] = val(in.xm[b][1]);
  double xi = in.xi_start;
  const double hm = in.knots_m[PM] - in.knots_m[PM - 1];
  bool ok = false, regular = true;
  for (int it = 0; it < 60; ++it) {
    double cv[2], dcv[2], fv, dfv;
    master(xi, xmv, pv, cv, dcv, fv, dfv);
    const double tt = dcv[0] * dcv[0] + dcv[1] * dcv[1];
    regular = dfv > 1e-8 * tt;  // a strict local minimum: ξ(x) is smooth there
    double step = fv / (regular ? dfv : tt);
    step = step > hm ? hm : (step < -hm ? -hm : step);
    xi -= step;
    if (std::abs(step) < 1e-15 * (1.0 + std::abs(xi)) || std::abs(fv) < 1e-15 * tt) {
      ok = true;
      break;
    }
  }
  // Not converged on this span's polynomial (a closest point just beyond the span's end, or a
  // degenerate one at the master's center of curvature, f′ ≈ 0): keep the start, the host's
  // closest point on the whole curve. At a degenerate point ξ is held fixed in the derivatives
  // (exact to first order since g_N is stationary in ξ); such points are far from contact.
  if (!ok) xi = in.xi_start;
  if (!ok && !(in.xi_start == in.xi_start)) return false;
  const int steps = !regular ? 0 : (in.with_slip ? 2 : 1);
  // In T the master curve is evaluated by its Taylor polynomial about the double ξ (exact: the
  // span's curve is a polynomial of degree PM), c⁽ᵏ⁾(ξ + δ) = Σⱼ c⁽ᵏ⁺ʲ⁾(ξ) δʲ/j! by Horner, with
  // the coefficients c⁽ʲ⁾(ξ) = Σ_b N_b⁽ʲ⁾(ξ) x_b: a few products in T instead of the Cox–de Boor
  // recursion on a T argument (the costliest part of the Hessian pass).
  T ck[PM + 1][2];
  if constexpr (!std::is_same_v<T, double>) {
    double D[PM + 1][PM + 1];
    basis::bspline_all_derivatives<PM>(in.knots_m, xi, D);
    for (int k = 0; k <= PM; ++k)
      for (int i = 0; i < 2; ++i) {
        ck[k][i] = 0.0;
        for (int b = 0; b <= PM; ++b) ck[k][i] += D[k][b] * in.xm[b][i];
      }
  }
  auto master_t = [&](const T& x, T* c, T* dc, T& f, T& df) {
    if constexpr (std::is_same_v<T, double>) {
      master(x, in.xm, p, c, dc, f, df);
    } else {
      const T dl = x - xi;
      T dlj[PM + 1], d2c[2];  // δ/j
      for (int j = 1; j <= PM; ++j) dlj[j] = dl / double(j);
      // The k-th derivative's polynomial: Σⱼ ck[k + j] dlʲ/j!, j = 0..PM − k, by Horner.
      auto derivative = [&](int k, int i) {
        T r = ck[PM][i];
        for (int j = PM - k; j >= 1; --j) r = ck[k + j - 1][i] + r * dlj[j];
        return r;
      };
      for (int i = 0; i < 2; ++i) {
        c[i] = derivative(0, i);
        dc[i] = derivative(1, i);
        d2c[i] = PM >= 2 ? derivative(2, i) : T(0.0);
      }
      f = (c[0] - p[0]) * dc[0] + (c[1] - p[1]) * dc[1];
      df = dc[0] * dc[0] + dc[1] * dc[1] + (c[0] - p[0]) * d2c[0] + (c[1] - p[1]) * d2c[1];
    }
  };
  T c[2], dc[2], f, df;
  T xit = xi;
  for (int s = 0; s < steps; ++s) {
    master_t(xit, c, dc, f, df);
    xit = xit - f / df;
  }
  master_t(xit, c, dc, f, df);
  const T tn = sqrt(dc[0] * dc[0] + dc[1] * dc[1]);
  const T g = ((p[0] - c[0]) * (-dc[1]) + (p[1] - c[1]) * dc[0]) / tn;
  for (int a = 0; a <= PS; ++a) {
    gap[a] += Ns[a] * g * dgamma;
    weight[a] += Ns[a] * dgamma;
  }
  if (in.with_slip) {
    const T s = (xit - in.xi_old) * tn;
    for (int a = 0; a <= PS; ++a) slip[a] += Ns[a] * s * dgamma;
  }
  return true;
}

/// \brief A whole segment facing one master span: point_contact at each of its nq Gauss points
/// (gap, slip and weight summed; slip only when in.xi_old is set and slip is not null).
template <int PS, int PM, class T>
KOKKOS_INLINE_FUNCTION bool segment_contact(const SegmentInput<PS, PM, T>& in, int nq,
                                            T gap[PS + 1], T slip[PS + 1], T weight[PS + 1]) {
  PointInput<PS, PM, T> pt;
  pt.knots_s = in.knots_s;
  pt.knots_m = in.knots_m;
  for (int a = 0; a <= PS; ++a) pt.xs[a][0] = in.xs[a][0], pt.xs[a][1] = in.xs[a][1];
  for (int b = 0; b <= PM; ++b) pt.xm[b][0] = in.xm[b][0], pt.xm[b][1] = in.xm[b][1];
  pt.with_slip = in.xi_old != nullptr && slip != nullptr;
  for (int q = 0; q < nq; ++q) {
    double t, w;
    basis::gauss_legendre(nq, q, t, w);
    pt.eta = in.eta0 + t * (in.eta1 - in.eta0);
    pt.weight = w * (in.eta1 - in.eta0);
    pt.xi_start = in.xi_start ? in.xi_start[q] : in.xi_guess;
    if (pt.with_slip) pt.xi_old = in.xi_old[q];
    if (!point_contact<PS, PM, T>(pt, gap, slip, weight)) return false;
  }
  return true;
}

/// \brief The weighted gap and weights alone (no slip).
template <int PS, int PM, class T>
KOKKOS_INLINE_FUNCTION bool segment_weighted_gap(const SegmentInput<PS, PM, T>& in, int nq,
                                                 T gap[PS + 1], T weight[PS + 1]) {
  return segment_contact<PS, PM, T>(in, nq, gap, nullptr, weight);
}

}  // namespace slipscale::contact
