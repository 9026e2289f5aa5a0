#pragma once
/// \file ogden.hpp
/// \brief Ogden deviatoric and volumetric energy functions of Appendix A (A.1), in plane strain,
/// written for any scalar type so that Sacado differentiates them (device-callable).

#include <Kokkos_Core.hpp>
#include <Sacado.hpp>
#include <cmath>

namespace slipscale::material {

/// \brief Ogden series Ψ^dev(B) = Σ_p γ_p/β_p (Σ_i Λ_i^{β_p/2} − 3) (A.1), d = 3.
/// Defaults: Reese & Govindjee (1998b), normalized so that ½ Σ_p γ_p β_p = 1, i.e. the branch
/// modulus μ_ox is the small-strain shear modulus.
struct OgdenSeries {
  static constexpr int num_terms = 3;
  double gamma[num_terms] = {0.660923, -0.231452, 0.049634};
  double beta[num_terms] = {1.8, -2.0, 7.0};
};

/// \brief tr(B^s) of a symmetric positive definite 2×2 matrix from its half trace m and
/// discriminant D = (B₁₁ − B₂₂)²/4 + B₁₂² (eigenvalues m ± √D).
///
/// (m+√D)^s + (m−√D)^s is even in √D, hence smooth in D; near equal eigenvalues (the reference
/// state) it is evaluated from its series 2 m^s Σ_k C(s,2k) (D/m²)^k so that derivatives of
/// every order stay finite there. The switch at D/m² = 1e-3 is below round-off (truncation
/// (1e-3)^6).
template <class T>
KOKKOS_INLINE_FUNCTION T trace_power_2x2(const T& m, const T& D, double s) {
  using std::pow;
  using std::sqrt;
  const double mv = Sacado::ScalarValue<T>::eval(m);
  const double Dv = Sacado::ScalarValue<T>::eval(D);
  if (Dv < 1e-3 * mv * mv) {
    constexpr int K = 5;
    double coef[K + 1];
    coef[0] = 1.0;
    for (int k = 1; k <= K; ++k)  // C(s,2k) = C(s,2k-2) (s-2k+2)(s-2k+1) / ((2k-1) 2k)
      coef[k] = coef[k - 1] * (s - 2 * k + 2) * (s - 2 * k + 1) / ((2.0 * k - 1.0) * 2.0 * k);
    const T x = D / (m * m);
    T sum = coef[K];
    for (int k = K - 1; k >= 0; --k) sum = sum * x + coef[k];
    return 2.0 * pow(m, s) * sum;
  }
  const T r = sqrt(D);
  return pow(m + r, s) + pow(m - r, s);
}

/// \brief tr(B^s) of a 2×2 SPD matrix and its first and second derivatives with respect to the
/// half trace m and the discriminant D (see trace_power_2x2), in closed form.
template <class T = double>
struct TracePower {
  T T0, Tm, TD, Tmm, TmD, TDD;
};

/// \brief What every term of a series shares at (m, D): whether the series branch applies
/// (D/m² < 1e-2), ln m there, else √D and ln x₁, ln x₂ of x₁,₂ = m ± √D, so that each power
/// costs one exp (x^e = exp(e ln x)).
struct TraceLogs {
  bool series;
  double lm, r, l1, l2;
};
KOKKOS_INLINE_FUNCTION TraceLogs trace_logs(double m, double D) {
  TraceLogs L{D < 1e-2 * m * m, 0.0, 0.0, 0.0, 0.0};
  if (L.series) {
    L.lm = std::log(m);
  } else {
    L.r = std::sqrt(D);
    L.l1 = std::log(m + L.r);
    L.l2 = std::log(m - L.r);
  }
  return L;
}

/// \brief TracePower at (m, D) for exponent s, with the shared logarithms L = trace_logs(m, D).
/// Near equal eigenvalues (D/m² < 1e-2) the series T = 2 Σ_k C(s,2k) m^{s−2k} D^k is
/// differentiated term by term (10 terms: truncation (1e-2)^8 even for T_DD); above, the
/// divided differences of x₁ = m + √D, x₂ = m − √D are used.
KOKKOS_INLINE_FUNCTION TracePower<double> trace_power_derivatives(double m, double D, double s,
                                                                  const TraceLogs& L) {
  TracePower<double> t{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  if (L.series) {
    // T = 2 m^s P(x), x = D/m², P = Σ_k C(s,2k) x^k (Horner, with P′ and P″), so that
    //   T_D = 2 m^{s−2} P′,  T_DD = 2 m^{s−4} P″,  T_m = 2 m^{s−1} (s P − 2x P′),
    //   T_mD = 2 m^{s−3} ((s−2) P′ − 2x P″),
    //   T_mm = 2 m^{s−2} ((s−1)(s P − 2x P′) − 2x ((s−2) P′ − 2x P″)).
    // C(s,2k) = C(s,2k−2) (s−2k+2)(s−2k+1) / ((2k−1) 2k), by a table of the reciprocals.
    constexpr int K = 9;
    constexpr double inv[K + 1] = {0.0,        1.0 / 2.0,   1.0 / 12.0,  1.0 / 30.0,  1.0 / 56.0,
                                   1.0 / 90.0, 1.0 / 132.0, 1.0 / 182.0, 1.0 / 240.0, 1.0 / 306.0};
    double coef[K + 1];
    coef[0] = 1.0;
    for (int k = 1; k <= K; ++k)
      coef[k] = coef[k - 1] * ((s - 2 * k + 2) * (s - 2 * k + 1)) * inv[k];
    const double im = 1.0 / m, x = D * im * im;
    double P = coef[K], P1 = K * coef[K], P2 = K * (K - 1) * coef[K];
    for (int k = K - 1; k >= 0; --k) {
      P = P * x + coef[k];
      if (k >= 1) P1 = P1 * x + k * coef[k];
      if (k >= 2) P2 = P2 * x + k * (k - 1) * coef[k];
    }
    const double ms = std::exp(s * L.lm);  // m^s
    const double a = s * P - 2.0 * x * P1, b = (s - 2.0) * P1 - 2.0 * x * P2;
    const double m1 = 2.0 * ms * im, m2 = m1 * im;  // 2 m^{s−1}, 2 m^{s−2}
    t.T0 = 2.0 * ms * P;
    t.Tm = m1 * a;
    t.TD = m2 * P1;
    t.Tmm = m2 * ((s - 1.0) * a - 2.0 * x * b);
    t.TmD = m2 * im * b;
    t.TDD = m2 * im * im * P2;
    return t;
  }
  const double r = L.r, x1 = m + r, x2 = m - r;
  const double p1 = std::exp((s - 2) * L.l1), p2 = std::exp((s - 2) * L.l2);  // x^{s−2}
  const double q1 = p1 * x1, q2 = p2 * x2;                                    // x^{s−1}
  const double h = 0.5 / r;  // 1/(2√D) = 1/(x₁ − x₂): one division for the four quotients
  t.T0 = q1 * x1 + q2 * x2;
  t.Tm = s * (q1 + q2);
  t.TD = s * (q1 - q2) * h;
  t.Tmm = s * (s - 1) * (p1 + p2);
  t.TmD = s * (s - 1) * (p1 - p2) * h;
  t.TDD = (s * (s - 1) * (p1 + p2) - s * (q1 - q2) * (2.0 * h)) * (h * h);  // 1/(4D), 1/(4D√D)
  return t;
}

/// \brief Invariants of the in-plane block of a plane-strain right Cauchy–Green tensor
/// c = (C₁₁, C₂₂, C₁₂), C₃₃ = 1: ζ = det C = J², half trace m, discriminant D.
template <class T>
struct PlaneInvariants {
  T zeta, m, D;
  KOKKOS_INLINE_FUNCTION explicit PlaneInvariants(const T c[3])
      : zeta(c[0] * c[1] - c[2] * c[2]),
        m(0.5 * (c[0] + c[1])),
        D(0.25 * (c[0] - c[1]) * (c[0] - c[1]) + c[2] * c[2]) {}
};

/// \brief Ψ^vol(ζ) = (ζ − ln ζ − 1)/4 (A.1), ζ = det b; κ Ψ^vol has bulk modulus κ at ζ = 1.
template <class T>
KOKKOS_INLINE_FUNCTION T psi_vol(const T& zeta) {
  using std::log;
  return 0.25 * (zeta - log(zeta) - 1.0);
}

/// \brief Ψ^dev(b^iso) (A.1) with Λ_i the eigenvalues of b^iso = ζ^{-1/3} b, whose in-plane
/// eigenvalues are those of c and whose out-of-plane one is c₃₃ (1 for the elastic branch).
template <class T>
KOKKOS_INLINE_FUNCTION T psi_dev(const OgdenSeries& o, const PlaneInvariants<T>& inv,
                                 const T& c33) {
  using std::pow;
  T sum = 0.0;
  for (int p = 0; p < OgdenSeries::num_terms; ++p) {
    const double s = 0.5 * o.beta[p];
    const T eig_sum = trace_power_2x2(inv.m, inv.D, s) + pow(c33, s);
    sum += (o.gamma[p] / o.beta[p]) * (pow(inv.zeta * c33, -o.beta[p] / 6.0) * eig_sum - 3.0);
  }
  return sum;
}

}  // namespace slipscale::material
