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

namespace detail {

/// The master curve c(ξ) = Σ_b N_b(ξ) x_b of one span at a double ξ and f(ξ) = (c − p)·c′,
/// f′ = c′·c′ + (c − p)·c″ (the closest-point condition and its derivative).
template <int PM>
KOKKOS_INLINE_FUNCTION void master_curve(const double* knots_m, double xi, const double (*xm)[2],
                                         const double pt[2], double c[2], double dc[2], double& f,
                                         double& df) {
  double Nm[PM + 1], dNm[PM + 1], d2Nm[PM + 1];
  basis::bspline_second_derivatives<PM>(knots_m, xi, Nm, dNm, d2Nm);
  double d2c[2];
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
}

/// The closest master point of p on the span, in double: Newton with the exact second
/// derivative, Gauss–Newton where the curvature term dominates (`regular` false: f′ ≈ 0, a
/// degenerate point at the master's center of curvature), steps capped at one span width.
/// Returns whether it converged; xi is the last iterate.
template <int PM>
KOKKOS_INLINE_FUNCTION bool closest_point(const double* knots_m, const double (*xm)[2],
                                          const double pv[2], double& xi, bool& regular) {
  const double hm = knots_m[PM] - knots_m[PM - 1];
  regular = true;
  for (int it = 0; it < 60; ++it) {
    double cv[2], dcv[2], fv, dfv;
    master_curve<PM>(knots_m, xi, xm, pv, cv, dcv, fv, dfv);
    const double tt = dcv[0] * dcv[0] + dcv[1] * dcv[1];
    regular = dfv > 1e-8 * tt;  // a strict local minimum: ξ(x) is smooth there
    double step = fv / (regular ? dfv : tt);
    step = step > hm ? hm : (step < -hm ? -hm : step);
    xi -= step;
    if (std::abs(step) < 1e-15 * (1.0 + std::abs(xi)) || std::abs(fv) < 1e-15 * tt) return true;
  }
  return false;
}

/// c⁽ᵏ⁾ at x = ξ₀ + δ for k = 0 … kmax (kmax ≤ 2; 0 above PM) from the master's Taylor
/// coefficients ck[j] = c⁽ʲ⁾(ξ₀): Σⱼ ck[k + j] δʲ/j!, j = 0..PM − k, by Horner.
template <int PM, class T>
KOKKOS_INLINE_FUNCTION void taylor_derivatives(const T (*ck)[2], double xi0, const T& x, int kmax,
                                               T (*out)[2]) {
  const T dl = x - xi0;
  T dlj[PM + 1];  // δ/j
  for (int j = 1; j <= PM; ++j) dlj[j] = dl / double(j);
  for (int k = 0; k <= kmax; ++k)
    for (int i = 0; i < 2; ++i) {
      if (k > PM) {
        out[k][i] = T(0.0);
        continue;
      }
      T r = ck[PM][i];
      for (int j = PM - k; j >= 1; --j) r = ck[k + j - 1][i] + r * dlj[j];
      out[k][i] = r;
    }
}

/// In T the master curve is evaluated by its Taylor polynomial about the double ξ (exact: the
/// span's curve is a polynomial of degree PM), c⁽ᵏ⁾(ξ + δ) = Σⱼ c⁽ᵏ⁺ʲ⁾(ξ) δʲ/j! by Horner, from
/// the coefficients ck[j] = c⁽ʲ⁾(ξ) = Σ_b N_b⁽ʲ⁾(ξ) x_b: a few products in T instead of the
/// Cox–de Boor recursion on a T argument (the costliest part of the Hessian pass). From ξ, `steps`
/// Newton steps in T on f = (c − p)·c′ = 0 carry the derivatives of ξ into xit (one step gives
/// dξ exactly, a second d²ξ: the Newton map has zero ξ-derivative at its fixed point); then
/// the curve's c and c′ at xit.
template <int PM, class T>
KOKKOS_INLINE_FUNCTION void closest_point_derivatives(const T (*ck)[2], double xi, const T p[2],
                                                      int steps, T& xit, T c[2], T dc[2]) {
  // c, c′ (and c″ with f, f′ when `newton`) at x = ξ + δ; at δ = 0 (the first step: xit = ξ,
  // a constant) the polynomials are their leading coefficients, exactly what Horner gives.
  auto master_t = [&](const T& x, bool at_xi, bool newton, T& f, T& df) {
    T d2c[2];
    if (at_xi) {
      for (int i = 0; i < 2; ++i) c[i] = ck[0][i], dc[i] = ck[1][i];
      if (newton)
        for (int i = 0; i < 2; ++i) d2c[i] = PM >= 2 ? ck[2][i] : T(0.0);
    } else {
      T d[3][2];
      taylor_derivatives<PM, T>(ck, xi, x, newton ? 2 : 1, d);
      for (int i = 0; i < 2; ++i) {
        c[i] = d[0][i];
        dc[i] = d[1][i];
        if (newton) d2c[i] = d[2][i];
      }
    }
    if (!newton) return;
    f = (c[0] - p[0]) * dc[0] + (c[1] - p[1]) * dc[1];
    df = dc[0] * dc[0] + dc[1] * dc[1] + (c[0] - p[0]) * d2c[0] + (c[1] - p[1]) * d2c[1];
  };
  T f, df;
  xit = xi;
  for (int s = 0; s < steps; ++s) {
    master_t(xit, s == 0, true, f, df);
    xit = xit - f / df;
  }
  master_t(xit, steps == 0, false, f, df);
}

/// ξ(z) of the closest point in T = SFad (first derivatives) or SFad of SFad (and second) of the
/// variables z = (p, c⁽⁰⁾, …, c⁽ᴾᴹ⁾) of point_contact_reduced (z index 2 + 2k + i for c⁽ᵏ⁾_i),
/// by the implicit function theorem on F(ξ, z) = (c(ξ) − p)·c′(ξ) = 0 at the double foot ξ₀
/// (δ = ξ − ξ₀ = 0, so c⁽ʲ⁾ = ck[j] and only c⁽⁰⁾, c⁽¹⁾ and p enter F, c⁽²⁾ F_ξ):
///   ξ_a = −F_a / F_ξ,  ξ_ab = −(F_ab + F_ξa ξ_b + F_ξb ξ_a + F_ξξ ξ_a ξ_b) / F_ξ,
/// with r = c − p, t = c′: F_p = −t, F_c⁽⁰⁾ = t, F_c⁽¹⁾ = r; F_ξ = t·t + r·c″; F_ξp = −c″,
/// F_ξc⁽⁰⁾ = c″, F_ξc⁽¹⁾ = 2t, F_ξc⁽²⁾ = r; F_ξξ = 3 t·c″ + r·c‴; F_(p_i)(c⁽¹⁾_i) = −1,
/// F_(c⁽⁰⁾_i)(c⁽¹⁾_i) = 1. The value is one Newton step from ξ₀, ξ₀ − F/F_ξ. The same ξ and
/// derivatives as Newton steps taken in T (closest_point_derivatives: one step gives ξ_a, a
/// second ξ_ab, each of them in nested Sacado arithmetic, the costliest part of the Hessian
/// pass) to round-off: BM_MortarContact/1 0.80 → 0.53 ms.
template <int PM, class T>
KOKKOS_INLINE_FUNCTION T implicit_foot(const double (*ck)[2], const double p[2], double xi0) {
  constexpr int nz = 2 + 2 * (PM + 1);
  const double r[2] = {ck[0][0] - p[0], ck[0][1] - p[1]}, t[2] = {ck[1][0], ck[1][1]};
  const double k2[2] = {PM >= 2 ? ck[2][0] : 0.0, PM >= 2 ? ck[2][1] : 0.0};
  const double k3[2] = {PM >= 3 ? ck[3][0] : 0.0, PM >= 3 ? ck[3][1] : 0.0};
  const double F = r[0] * t[0] + r[1] * t[1];
  const double A = t[0] * t[0] + t[1] * t[1] + r[0] * k2[0] + r[1] * k2[1];
  const double Fxx = 3.0 * (t[0] * k2[0] + t[1] * k2[1]) + r[0] * k3[0] + r[1] * k3[1];
  double Fz[nz] = {}, Fxz[nz] = {}, xz[nz];
  for (int i = 0; i < 2; ++i) {
    Fz[i] = -t[i], Fz[2 + i] = t[i], Fz[4 + i] = r[i];
    Fxz[i] = -k2[i], Fxz[2 + i] = k2[i], Fxz[4 + i] = 2.0 * t[i];
    if (PM >= 2) Fxz[6 + i] = r[i];
  }
  const double iA = 1.0 / A;
  for (int a = 0; a < nz; ++a) xz[a] = -Fz[a] * iA;
  using V = typename T::value_type;
  T x;
  if constexpr (std::is_same_v<V, double>) {
    x = T(nz, xi0 - F / A);
    for (int a = 0; a < nz; ++a) x.fastAccessDx(a) = xz[a];
  } else {
    V v(nz, xi0 - F / A);
    for (int a = 0; a < nz; ++a) v.fastAccessDx(a) = xz[a];
    x = T(nz, v);
    for (int a = 0; a < nz; ++a) {
      V d(nz, xz[a]);
      for (int b = 0; b < nz; ++b) {
        double Fab = 0.0;  // F_zz: (p_i, c⁽¹⁾_i) → −1, (c⁽⁰⁾_i, c⁽¹⁾_i) → 1
        const int lo = a < b ? a : b, hi = a < b ? b : a;
        if (hi == lo + 4 && lo < 2) Fab = -1.0;
        if (hi == lo + 2 && lo >= 2 && lo < 4) Fab = 1.0;
        d.fastAccessDx(b) = -(Fab + Fxz[a] * xz[b] + Fxz[b] * xz[a] + Fxx * xz[a] * xz[b]) * iA;
      }
      x.fastAccessDx(a) = d;
    }
  }
  return x;
}

/// c and c′ in T at x (T of ξ, e.g. implicit_foot), by their Taylor polynomials about the double
/// ξ₀ with the coefficients ck (closest_point_derivatives' evaluation without its Newton steps).
template <int PM, class T>
KOKKOS_INLINE_FUNCTION void master_at(const T (*ck)[2], double xi0, const T& x, T c[2], T dc[2]) {
  T d[2][2];
  taylor_derivatives<PM, T>(ck, xi0, x, 1, d);
  for (int i = 0; i < 2; ++i) c[i] = d[0][i], dc[i] = d[1][i];
}

/// The double part of a point: its slave functions (N_a, N_a′ at η), the closest master point ξ
/// and how many Newton steps in T its derivatives need (0 at a degenerate point: ξ held fixed,
/// exact to first order since g_N is stationary in ξ; such points are far from contact).
template <int PS>
struct PointFrame {
  double Ns[PS + 1], dNs[PS + 1];
  double xi;
  int steps;
};

/// The closest point of the slave point pv (fr.Ns set) into fr; false if the projection failed
/// and the start is not a number.
template <int PS, int PM, class T>
KOKKOS_INLINE_FUNCTION bool point_frame(const PointInput<PS, PM, T>& in, const double pv[2],
                                        PointFrame<PS>& fr) {
  auto val = [](const T& v) { return Sacado::ScalarValue<T>::eval(v); };
  double xmv[PM + 1][2];
  for (int b = 0; b <= PM; ++b) xmv[b][0] = val(in.xm[b][0]), xmv[b][1] = val(in.xm[b][1]);
  fr.xi = in.xi_start;
  bool regular = true;
  const bool ok = closest_point<PM>(in.knots_m, xmv, pv, fr.xi, regular);
  // Not converged on this span's polynomial (a closest point just beyond the span's end, or a
  // degenerate one, f′ ≈ 0): keep the start, the host's closest point on the whole curve.
  if (!ok) fr.xi = in.xi_start;
  if (!ok && !(in.xi_start == in.xi_start)) return false;
  fr.steps = !regular ? 0 : (in.with_slip ? 2 : 1);
  return true;
}

}  // namespace detail

/// \brief Adds the point's contributions to, for the PS+1 slave functions of its span,
///   gap[a]    += N_a g_N dΓ,   g_N = (x_s − x_m)·n_m at the closest master point ξ,
///   slip[a]   += N_a (ξ − ξₙ) ‖∂x_m/∂ξ‖ dΓ   (only with_slip),
///   weight[a] += N_a dΓ.
/// The slip is the relative tangential motion of the slave material point over the step,
/// measured in the master's convective coordinate: invariant under rigid motions of the pair
/// (frame-indifferent), zero for a rigid motion of both bodies together.
/// The projection converges in double (detail::closest_point), then Newton steps in T at the
/// solution carry the derivatives of ξ (detail::closest_point_derivatives): one step gives
/// dξ/dx exactly (all the gap needs to second order: g_N is stationary in ξ at the closest
/// point), a second gives d²ξ exactly, which the slip needs. Returns false if the projection
/// does not converge. The mortar kernel differentiates the same integrand in fewer variables
/// (point_contact_reduced).
template <int PS, int PM, class T>
KOKKOS_INLINE_FUNCTION bool point_contact(const PointInput<PS, PM, T>& in, T gap[PS + 1],
                                          T slip[PS + 1], T weight[PS + 1]) {
  using std::sqrt;
  auto val = [](const T& v) { return Sacado::ScalarValue<T>::eval(v); };
  detail::PointFrame<PS> fr;
  const double *Ns = fr.Ns, *dNs = fr.dNs;
  basis::BSpline<PS>::eval(in.knots_s, in.eta, fr.Ns, fr.dNs);
  T p[2] = {0.0, 0.0}, dp[2] = {0.0, 0.0};
  for (int a = 0; a <= PS; ++a)
    for (int i = 0; i < 2; ++i) {
      p[i] += Ns[a] * in.xs[a][i];
      dp[i] += dNs[a] * in.xs[a][i];
    }
  const T dgamma = in.weight * sqrt(dp[0] * dp[0] + dp[1] * dp[1]);
  const double pv[2] = {val(p[0]), val(p[1])};
  if (!detail::point_frame<PS, PM, T>(in, pv, fr)) return false;
  T c[2], dc[2], xit;
  if constexpr (std::is_same_v<T, double>) {
    double f, df;
    xit = fr.xi;
    for (int s = 0; s < fr.steps; ++s) {
      detail::master_curve<PM>(in.knots_m, xit, in.xm, p, c, dc, f, df);
      xit = xit - f / df;
    }
    detail::master_curve<PM>(in.knots_m, xit, in.xm, p, c, dc, f, df);
  } else {
    double D[PM + 1][PM + 1];
    basis::bspline_all_derivatives<PM>(in.knots_m, fr.xi, D);
    T ck[PM + 1][2];
    for (int k = 0; k <= PM; ++k)
      for (int i = 0; i < 2; ++i) {
        ck[k][i] = 0.0;
        for (int b = 0; b <= PM; ++b) ck[k][i] += D[k][b] * in.xm[b][i];
      }
    detail::closest_point_derivatives<PM, T>(ck, fr.xi, p, fr.steps, xit, c, dc);
  }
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

/// \brief A point's scalars for the derivatives: G = g W, Sl = s W and W = dΓ = w ‖p′‖, with g
/// = g_N and s = (ξ − ξₙ) ‖c′‖ in T of the 2 + 2(PM + 1) variables z = (p, c⁽⁰⁾(ξ), …, c⁽ᴾᴹ⁾(ξ))
/// and W, which depends on p′ alone, with its derivatives in closed form. `first`/`second` give
/// the derivatives of f W (f = g or s) in the reduced variables y = (p, p′, c⁽ᵏ⁾) of
/// point_contact_reduced by the product rule: the nested pass differentiates in 12 variables
/// instead of 14 (quartic master), about (13/15)² of the work.
template <class T>
struct ReducedPoint {
  T g, s;
  double W, dW[2], d2W[2][2];

  /// z index of y index r (−1 for p′).
  KOKKOS_INLINE_FUNCTION static int z(int r) { return r < 2 ? r : (r < 4 ? -1 : r - 2); }
  KOKKOS_INLINE_FUNCTION static double value(const T& f) { return Sacado::ScalarValue<T>::eval(f); }
  KOKKOS_INLINE_FUNCTION static double dz(const T& f, int a) {
    return Sacado::ScalarValue<std::decay_t<decltype(f.dx(a))>>::eval(f.dx(a));
  }
  /// ∂(f W)/∂y_r.
  KOKKOS_INLINE_FUNCTION double first(const T& f, int r) const {
    const int a = z(r);
    return a >= 0 ? W * dz(f, a) : value(f) * dW[r - 2];
  }
  /// ∂²(f W)/∂y_r∂y_q (T nested: f.dx(a).dx(b) are the second derivatives).
  KOKKOS_INLINE_FUNCTION double second(const T& f, int r, int q) const {
    const int a = z(r), b = z(q);
    if (a >= 0 && b >= 0) return W * f.dx(a).dx(b);
    if (a >= 0) return dz(f, a) * dW[q - 2];
    if (b >= 0) return dz(f, b) * dW[r - 2];
    return value(f) * d2W[r - 2][q - 2];
  }
};

/// \brief The point's integrand in its reduced variables, for the derivatives. Every quantity of
/// a point depends on the 20 control-point coordinates (quartic/quartic) only through
/// y = (p, p′, c⁽⁰⁾(ξ), …, c⁽ᴾᴹ⁾(ξ)) ∈ ℝ^{4 + 2(PM+1)}: the slave point and tangent are linear in
/// the slave coordinates (N_a, N_a′) and the master's Taylor coefficients at the double ξ are
/// linear in the master's (N_b⁽ᵏ⁾(ξ)), with the same ξ as point_contact. T differentiates g and
/// s in z = (p, c⁽ᵏ⁾) (`seed(j, value)` makes variable j of z; ReducedPoint adds W = w‖p′‖ by
/// the product rule), and the caller maps derivatives back with the chain rule through the
/// constant matrix ∂y/∂x, whose entries this writes: `ys[a]` = (N_a, N_a′) for slave
/// coordinate (a, i) onto y_i, y_{2+i}, and `ym[b][k]` = N_b⁽ᵏ⁾(ξ) for master coordinate (b, i)
/// onto y_{4+2k+i}. G = g W, Sl = s W (with_slip) and W are the point scalars, so that
/// gap[a] = N_a G etc.
template <int PS, int PM, class T, class Seed>
KOKKOS_INLINE_FUNCTION bool point_contact_reduced(const PointInput<PS, PM, double>& in,
                                                  const Seed& seed, double Ns[PS + 1],
                                                  double ys[PS + 1][2], double ym[PM + 1][PM + 1],
                                                  ReducedPoint<T>& out) {
  using std::sqrt;
  detail::PointFrame<PS> fr;
  basis::BSpline<PS>::eval(in.knots_s, in.eta, fr.Ns, fr.dNs);
  double pv[2] = {0.0, 0.0}, dpv[2] = {0.0, 0.0};
  for (int a = 0; a <= PS; ++a)
    for (int i = 0; i < 2; ++i) {
      pv[i] += fr.Ns[a] * in.xs[a][i];
      dpv[i] += fr.dNs[a] * in.xs[a][i];
    }
  if (!detail::point_frame<PS, PM, double>(in, pv, fr)) return false;
  for (int a = 0; a <= PS; ++a) Ns[a] = fr.Ns[a], ys[a][0] = fr.Ns[a], ys[a][1] = fr.dNs[a];
  double D[PM + 1][PM + 1];
  basis::bspline_all_derivatives<PM>(in.knots_m, fr.xi, D);
  for (int b = 0; b <= PM; ++b)
    for (int k = 0; k <= PM; ++k) ym[b][k] = D[k][b];
  const T p[2] = {seed(0, pv[0]), seed(1, pv[1])};
  T ck[PM + 1][2];
  double ckv[PM + 1][2];
  for (int k = 0; k <= PM; ++k)
    for (int i = 0; i < 2; ++i) {
      double v = 0.0;
      for (int b = 0; b <= PM; ++b) v += D[k][b] * in.xm[b][i];
      ckv[k][i] = v;
      ck[k][i] = seed(2 + 2 * k + i, v);
    }
  T c[2], dc[2], xit;
  if (fr.steps == 0) {  // a degenerate point: ξ held fixed
    detail::closest_point_derivatives<PM, T>(ck, fr.xi, p, 0, xit, c, dc);
  } else {
    xit = detail::implicit_foot<PM, T>(ckv, pv, fr.xi);
    detail::master_at<PM, T>(ck, fr.xi, xit, c, dc);
  }
  const T tn = sqrt(dc[0] * dc[0] + dc[1] * dc[1]);
  out.g = ((p[0] - c[0]) * (-dc[1]) + (p[1] - c[1]) * dc[0]) / tn;
  out.s = in.with_slip ? T((xit - in.xi_old) * tn) : T(0.0);
  // W = w ‖p′‖: ∂W/∂p′_i = w u_i, ∂²W/∂p′_i∂p′_j = w (δ_ij − u_i u_j)/‖p′‖, u = p′/‖p′‖.
  const double len = sqrt(dpv[0] * dpv[0] + dpv[1] * dpv[1]);
  const double u[2] = {dpv[0] / len, dpv[1] / len};
  out.W = in.weight * len;
  for (int i = 0; i < 2; ++i) {
    out.dW[i] = in.weight * u[i];
    for (int j = 0; j < 2; ++j) out.d2W[i][j] = in.weight * ((i == j) - u[i] * u[j]) / len;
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
