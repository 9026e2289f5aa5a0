#pragma once
/// \file mortar_gap.hpp
/// \brief Mortar segment integrand of the weighted normal gap (DESIGN.md §1.5), device-callable
/// and templated on the scalar so that Sacado differentiates it with respect to the control
/// points of the slave and master spans (consistent linearization of the contact terms).

#include <Kokkos_Macros.hpp>
#include <Sacado.hpp>
#include <cmath>

#include "basis/bspline.hpp"
#include "basis/quadrature.hpp"

namespace slipscale::contact {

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
};

/// \brief Adds ∫ N_a g_N dΓ and ∫ N_a dΓ over the segment (nq Gauss points) for the PS+1 slave
/// functions of the span; g_N = (x_s − x_m)·n_m at the closest point of the master span. The
/// projection converges in double (Newton with the exact second derivative), then one Newton
/// step in T at the solution carries dξ/dx. Returns false if a projection does not converge.
template <int PS, int PM, class T>
KOKKOS_INLINE_FUNCTION bool segment_weighted_gap(const SegmentInput<PS, PM, T>& in, int nq,
                                                 T gap[PS + 1], T weight[PS + 1]) {
  using std::sqrt;
  auto val = [](const T& v) { return Sacado::ScalarValue<T>::eval(v); };
  for (int q = 0; q < nq; ++q) {
    double t, w;
    basis::gauss_legendre(nq, q, t, w);
    const double eta = in.eta0 + t * (in.eta1 - in.eta0);
    double Ns[PS + 1], dNs[PS + 1];
    basis::BSpline<PS>::eval(in.knots_s, eta, Ns, dNs);
    T p[2] = {0.0, 0.0}, dp[2] = {0.0, 0.0};
    for (int a = 0; a <= PS; ++a)
      for (int i = 0; i < 2; ++i) {
        p[i] += Ns[a] * in.xs[a][i];
        dp[i] += dNs[a] * in.xs[a][i];
      }
    const T dgamma = w * (in.eta1 - in.eta0) * sqrt(dp[0] * dp[0] + dp[1] * dp[1]);
    // f(ξ) = (c(ξ) − p)·c′(ξ) = 0, f′ = c′·c′ + (c − p)·c″; the master span basis is evaluated
    // in T at ξ (exact derivatives in ξ to every order).
    auto master = [&](const T& xi, T c[2], T dc[2], T& f, T& df) {
      T Nm[PM + 1], dNm[PM + 1], d2Nm[PM + 1];
      basis::bspline_second_derivatives<PM, T>(in.knots_m, xi, Nm, dNm, d2Nm);
      T d2c[2];
      for (int i = 0; i < 2; ++i) {
        c[i] = 0.0, dc[i] = 0.0, d2c[i] = 0.0;
        for (int b = 0; b <= PM; ++b) {
          c[i] += Nm[b] * in.xm[b][i];
          dc[i] += dNm[b] * in.xm[b][i];
          d2c[i] += d2Nm[b] * in.xm[b][i];
        }
      }
      f = (c[0] - p[0]) * dc[0] + (c[1] - p[1]) * dc[1];
      df = dc[0] * dc[0] + dc[1] * dc[1] + (c[0] - p[0]) * d2c[0] + (c[1] - p[1]) * d2c[1];
    };
    double xi = in.xi_guess;
    bool ok = false;
    T c[2], dc[2], f, df;
    for (int it = 0; it < 50; ++it) {
      master(T(xi), c, dc, f, df);
      const double step = val(f) / val(df);
      xi -= step;
      if (std::abs(step) < 1e-15 * (1.0 + std::abs(xi))) {
        ok = true;
        break;
      }
    }
    if (!ok) return false;
    // One Newton step in T at the solution carries the exact dξ/dx. That is all the gap needs
    // up to second derivatives: g_N is stationary in ξ at the closest point ((x_s − c) ⊥ c′),
    // so ξ's own second derivatives do not enter (checked by the Hessian test).
    T xit = xi;
    master(xit, c, dc, f, df);
    xit = xit - f / df;
    master(xit, c, dc, f, df);
    const T tn = sqrt(dc[0] * dc[0] + dc[1] * dc[1]);
    const T g = ((p[0] - c[0]) * (-dc[1]) + (p[1] - c[1]) * dc[0]) / tn;
    for (int a = 0; a <= PS; ++a) {
      gap[a] += Ns[a] * g * dgamma;
      weight[a] += Ns[a] * dgamma;
    }
  }
  return true;
}

}  // namespace slipscale::contact
