// B-spline basis: partition of unity, derivatives against finite differences, linear
// reproduction, C^{P-1} continuity across the periodic seam; Gauss rules.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "basis/bspline.hpp"
#include "basis/degree_dispatch.hpp"
#include "basis/quadrature.hpp"
#include "geometry/knot_vector.hpp"
#include "geometry/patch.hpp"

namespace {

using slipscale::geometry::evaluate_basis;
using slipscale::geometry::KnotVector;

struct Case {
  int degree;
  bool periodic;
};

class BSplineTest : public ::testing::TestWithParam<Case> {};

std::vector<double> sample_points(const KnotVector& kv, int n) {
  std::mt19937 gen(42);
  std::uniform_real_distribution<double> u(0.0, kv.extent());
  std::vector<double> t(n);
  for (double& x : t) x = u(gen);
  t.push_back(0.0);
  t.push_back(kv.span_width());  // a knot
  return t;
}

// Value of the spline Σ c_i N_i at t.
double spline(const KnotVector& kv, const std::vector<double>& c, double t, double* deriv) {
  double N[5], dN[5];
  const int e = evaluate_basis(kv, t, N, dN);
  double s = 0.0, d = 0.0;
  for (int a = 0; a <= kv.degree(); ++a) {
    const int i = kv.wrap(kv.first_basis(e) + a);
    s += c[i] * N[a];
    d += c[i] * dN[a];
  }
  if (deriv) *deriv = d;
  return s;
}

// The same on a given span (for one-sided limits at its ends).
double spline_on_span(const KnotVector& kv, const std::vector<double>& c, int e, double t,
                      double* deriv) {
  double N[5], dN[5];
  slipscale::basis::with_degree(kv.degree(), [&](auto pc) {
    slipscale::basis::BSpline<decltype(pc)::value>::eval(kv.span_knots(e), t, N, dN);
  });
  double s = 0.0, d = 0.0;
  for (int a = 0; a <= kv.degree(); ++a) {
    const int i = kv.wrap(kv.first_basis(e) + a);
    s += c[i] * N[a];
    d += c[i] * dN[a];
  }
  *deriv = d;
  return s;
}

TEST_P(BSplineTest, PartitionOfUnityAndNonNegativity) {
  const auto [P, periodic] = GetParam();
  KnotVector kv(P, 7, 3.5, periodic);
  for (double t : sample_points(kv, 200)) {
    double N[5], dN[5];
    evaluate_basis(kv, t, N, dN);
    double s = 0.0, ds = 0.0;
    for (int a = 0; a <= P; ++a) {
      EXPECT_GE(N[a], -1e-15);
      s += N[a];
      ds += dN[a];
    }
    EXPECT_NEAR(s, 1.0, 1e-14);
    EXPECT_NEAR(ds, 0.0, 1e-12);
  }
}

TEST_P(BSplineTest, DerivativesMatchFiniteDifferences) {
  const auto [P, periodic] = GetParam();
  KnotVector kv(P, 6, 2.0, periodic);
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> c(kv.num_basis());
  for (double& x : c) x = u(gen);
  const double h = 1e-6;
  for (int e = 0; e < kv.num_spans(); ++e)
    for (double s : {0.13, 0.5, 0.91}) {  // interior of spans: the spline is smooth there
      const double t = kv.span_begin(e) + s * kv.span_width();
      double d;
      spline(kv, c, t, &d);
      const double fd = (spline(kv, c, t + h, nullptr) - spline(kv, c, t - h, nullptr)) / (2 * h);
      EXPECT_NEAR(d, fd, 1e-7 * std::max(1.0, std::abs(d)));
    }
}

TEST_P(BSplineTest, SecondDerivativesMatchFiniteDifferencesOfTheFirst) {
  const auto [P, periodic] = GetParam();
  KnotVector kv(P, 6, 2.0, periodic);
  const double h = 1e-6;
  for (int e = 0; e < kv.num_spans(); ++e)
    for (double s : {0.2, 0.55, 0.8}) {
      const double t = kv.span_begin(e) + s * kv.span_width();
      double N[5], dN[5], d2N[5], Np[5], dNp[5], Nm[5], dNm[5], N1[5], dN1[5];
      slipscale::basis::with_degree(P, [&](auto pc) {
        constexpr int PP = decltype(pc)::value;
        slipscale::basis::bspline_second_derivatives<PP>(kv.span_knots(e), t, N, dN, d2N);
        slipscale::basis::BSpline<PP>::eval(kv.span_knots(e), t + h, Np, dNp);
        slipscale::basis::BSpline<PP>::eval(kv.span_knots(e), t - h, Nm, dNm);
        slipscale::basis::BSpline<PP>::eval(kv.span_knots(e), t, N1, dN1);
      });
      for (int a = 0; a <= P; ++a) {
        EXPECT_NEAR(N[a], N1[a], 1e-15);
        EXPECT_NEAR(dN[a], dN1[a], 1e-13);
        EXPECT_NEAR(d2N[a], (dNp[a] - dNm[a]) / (2 * h), 1e-6 * std::max(1.0, std::abs(d2N[a])));
      }
    }
}

TEST_P(BSplineTest, ReproducesLinearFieldsExactly) {
  const auto [P, periodic] = GetParam();
  KnotVector kv(P, 9, 4.0, periodic);
  for (double t : sample_points(kv, 100)) {
    double N[5], dN[5];
    const int e = evaluate_basis(kv, t, N, dN);
    double x = 0.0, dx = 0.0;
    for (int a = 0; a <= P; ++a) {
      // Greville abscissa of the unwrapped index: the periodic images are shifts by L.
      const double g = kv.greville(kv.first_basis(e) + a);
      x += N[a] * g;
      dx += dN[a] * g;
    }
    const double tl = periodic ? t - kv.extent() * std::floor(t / kv.extent()) : t;
    EXPECT_NEAR(x, tl, 1e-13);
    EXPECT_NEAR(dx, 1.0, 1e-12);
  }
}

TEST_P(BSplineTest, PeriodicSeamIsCpMinusOne) {
  const auto [P, periodic] = GetParam();
  if (!periodic) GTEST_SKIP() << "open knot vectors have no seam";
  KnotVector kv(P, 8, 2.0, true);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> c(kv.num_basis());
  for (double& x : c) x = u(gen);
  const double L = kv.extent();
  // Value and first derivative: left limit (last span at t = L) equals right limit (t = 0).
  double dl, dr;
  const double vl = spline_on_span(kv, c, kv.num_spans() - 1, L, &dl);
  const double vr = spline(kv, c, 0.0, &dr);
  EXPECT_NEAR(vl, vr, 1e-14);
  if (P >= 2) EXPECT_NEAR(dl, dr, 1e-12);
  // Second derivative (P >= 3): one-sided differences of the exact first derivative.
  const double h = 1e-6;
  double d_in_left, d_in_right;
  spline(kv, c, L - h, &d_in_left);
  spline(kv, c, h, &d_in_right);
  const double jump2 = (d_in_right - dr) / h - (dl - d_in_left) / h;
  if (P >= 3)
    EXPECT_LT(std::abs(jump2), 1e-3);
  else if (P == 2)
    EXPECT_GT(std::abs(jump2), 1e-2);  // a quadratic's second derivative does jump
}

INSTANTIATE_TEST_SUITE_P(Degrees, BSplineTest,
                         ::testing::Values(Case{1, true}, Case{2, true}, Case{3, true},
                                           Case{4, true}, Case{1, false}, Case{2, false},
                                           Case{3, false}, Case{4, false}));

TEST(Quadrature, GaussRulesAreExactToDegree2nMinus1) {
  for (int n = 1; n <= slipscale::basis::max_gauss_points; ++n)
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double s = 0.0;
      for (int i = 0; i < n; ++i) {
        double x, w;
        slipscale::basis::gauss_legendre(n, i, x, w);
        s += w * std::pow(x, k);
      }
      EXPECT_NEAR(s, 1.0 / (k + 1), 1e-15) << "n=" << n << " k=" << k;
    }
}

}  // namespace
