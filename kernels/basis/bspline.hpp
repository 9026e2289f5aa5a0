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

/// \brief Derivatives 0..ND of the P+1 functions of a span at x: ders[k][r] = d^k N_r/dx^k
/// (Piegl & Tiller A2.3; ND ≤ P, higher ones vanish on a span). With ND = P, in double, they are
/// the Taylor coefficients of the span's polynomials about x.
template <int P, int ND = P>
KOKKOS_INLINE_FUNCTION void bspline_all_derivatives(const double* knots, double x,
                                                    double (*ders)[P + 1]) {
  static_assert(ND >= 0 && ND <= P, "bspline_all_derivatives: 0 <= ND <= P");
  double ndu[P + 1][P + 1];
  bspline_table<P, double>(knots, x, ndu);
  for (int r = 0; r <= P; ++r) {
    ders[0][r] = ndu[r][P];
    double a[2][P + 1] = {};
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= ND; ++k) {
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
  for (int k = 1; k <= ND; ++k) {
    for (int r = 0; r <= P; ++r) ders[k][r] *= factor;
    factor *= P - k;
  }
}

/// \brief Values, first and second derivatives of the P+1 functions of a span; d2N is zero for
/// P = 1.
template <int P>
KOKKOS_INLINE_FUNCTION void bspline_second_derivatives(const double* knots, double x, double* N,
                                                       double* dN, double* d2N) {
  constexpr int nd = P < 2 ? P : 2;
  double ders[P + 1][P + 1];
  bspline_all_derivatives<P, nd>(knots, x, ders);
  for (int r = 0; r <= P; ++r) {
    N[r] = ders[0][r];
    dN[r] = ders[1][r];
    d2N[r] = nd >= 2 ? ders[2][r] : 0.0;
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
