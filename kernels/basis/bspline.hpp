#pragma once
/// \file bspline.hpp
/// \brief B-spline basis of compile-time degree P on one knot span (device-callable).

#include <Kokkos_Macros.hpp>

namespace slipscale::basis {

/// \brief Piegl & Tiller's triangular table on one span: basis values of degree 0..P in the
/// upper triangle (ndu[r][j]), knot differences in the lower one (A2.2). `knots` as in BSpline.
template <int P, class T>
KOKKOS_INLINE_FUNCTION void bspline_table(const double* knots, const T& x, T (*ndu)[P + 1]) {
  T left[P + 1];
  T right[P + 1];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= P; ++j) {
    left[j] = x - knots[P - j];
    right[j] = knots[P - 1 + j] - x;
    T saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];  // knot differences (lower triangle)
      const T temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;  // basis values (upper triangle)
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
}

/// \brief B-spline basis functions of degree P and their first derivatives on one knot span.
///
/// The span is [t_s, t_{s+1}]; `knots` holds the 2P knots t_{s-P+1} .. t_{s+P}, so the span is
/// [knots[P-1], knots[P]]. The P+1 non-zero functions N_{s-P} .. N_s are returned in that
/// order. Cox–de Boor recursion in the triangular-table form of Piegl & Tiller (A2.2/A2.3);
/// works for periodic (uniform) and open (clamped) knot vectors alike.
template <int P>
struct BSpline {
  static_assert(P >= 1 && P <= 4, "slipscale supports B-spline degrees 1..4");
  static constexpr int degree = P;
  static constexpr int num_basis = P + 1;
  static constexpr int num_local_knots = 2 * P;

  /// \brief Values N[0..P] and derivatives dN[0..P] (with respect to x) at x in the span.
  KOKKOS_INLINE_FUNCTION static void eval(const double* knots, double x, double* N, double* dN) {
    double ndu[P + 1][P + 1];
    bspline_table<P, double>(knots, x, ndu);
    for (int r = 0; r <= P; ++r) {
      N[r] = ndu[r][P];
      double d = 0.0;
      if (r >= 1) d += ndu[r - 1][P - 1] / ndu[P][r - 1];
      if (r <= P - 1) d -= ndu[r][P - 1] / ndu[P][r];
      dN[r] = P * d;
    }
  }
};

/// \brief Values, first and second derivatives of the P+1 functions of a span (Piegl & Tiller
/// A2.3 with two derivatives); d2N is zero for P = 1. Only +, −, ×, ÷ on x: any scalar type
/// (e.g. Sacado) gets exact derivatives with respect to x.
template <int P, class T = double>
KOKKOS_INLINE_FUNCTION void bspline_second_derivatives(const double* knots, const T& x, T* N, T* dN,
                                                       T* d2N) {
  T ndu[P + 1][P + 1];
  bspline_table<P, T>(knots, x, ndu);
  constexpr int n = P < 2 ? P : 2;
  for (int r = 0; r <= P; ++r) {
    N[r] = ndu[r][P];
    T a[2][P + 1];
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    T ders[3] = {ndu[r][P], 0.0, 0.0};
    for (int k = 1; k <= n; ++k) {
      T d = 0.0;
      const int rk = r - k, pk = P - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : P - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k] = d;
      const int t = s1;
      s1 = s2;
      s2 = t;
    }
    dN[r] = P * ders[1];
    d2N[r] = P * (P - 1) * ders[2];
  }
}

/// \brief Every derivative of the P+1 functions of a span at x: ders[k][r] = d^k N_r/dx^k,
/// k = 0..P (Piegl & Tiller A2.3 with n = P; higher ones vanish on a span). In double: the
/// Taylor coefficients of the span's polynomials about x.
template <int P>
KOKKOS_INLINE_FUNCTION void bspline_all_derivatives(const double* knots, double x,
                                                    double (*ders)[P + 1]) {
  double ndu[P + 1][P + 1];
  bspline_table<P, double>(knots, x, ndu);
  for (int r = 0; r <= P; ++r) {
    ders[0][r] = ndu[r][P];
    double a[2][P + 1] = {};
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= P; ++k) {
      double d = 0.0;
      const int rk = r - k, pk = P - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : P - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k][r] = d;
      const int t = s1;
      s1 = s2;
      s2 = t;
    }
  }
  double factor = P;  // P!/(P − k)!
  for (int k = 1; k <= P; ++k) {
    for (int r = 0; r <= P; ++r) ders[k][r] *= factor;
    factor *= P - k;
  }
}

/// \brief Tensor-product basis on one element: N_A(ξ,η) = N_a(ξ) M_b(η), A = a + (P+1) b.
template <int P>
struct TensorBasis {
  static constexpr int n1 = P + 1;
  static constexpr int num_basis = n1 * n1;

  KOKKOS_INLINE_FUNCTION static void eval(const double* Nx, const double* dNx, const double* Ny,
                                          const double* dNy, double* N, double* dNdxi,
                                          double* dNdeta) {
    for (int b = 0; b < n1; ++b)
      for (int a = 0; a < n1; ++a) {
        const int A = a + n1 * b;
        N[A] = Nx[a] * Ny[b];
        dNdxi[A] = dNx[a] * Ny[b];
        dNdeta[A] = Nx[a] * dNy[b];
      }
  }
};

}  // namespace slipscale::basis
