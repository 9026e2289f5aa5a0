// Mortar segment gap integrand: exact for a flat offset; Sacado derivatives with respect to the
// control points of both spans equal finite differences (the consistent linearization).
#include <gtest/gtest.h>

#include <functional>

#include <cmath>
#include <random>

#include "contact/mortar_gap.hpp"

namespace {

using namespace slipscale;
constexpr int PS = 2, PM = 3;
constexpr int nd = 2 * (PS + 1) + 2 * (PM + 1);

// Uniform knots of span 0 ([0, h]) and the Greville abscissae of its functions (unwrapped).
struct Span {
  double knots[8];
  double greville[5];
  Span(int P, double h, double shift) {
    for (int k = 0; k < 2 * P; ++k) knots[k] = (k - P + 1) * h + shift;
    for (int a = 0; a <= P; ++a) greville[a] = (a - P + 0.5 * (P + 1)) * h + shift;
  }
};

// Master parameters ξₙ of the Gauss points at an earlier time (any fixed numbers will do).
const double xi_old[6] = {0.05, 0.12, 0.31, 0.42, 0.55, 0.61};

template <class T>
void evaluate(const Span& s, const Span& m, const T* dofs, double eta0, double eta1, T* gap,
              T* weight, T* slip = nullptr) {
  contact::SegmentInput<PS, PM, T> in;
  in.knots_s = s.knots;
  in.knots_m = m.knots;
  int k = 0;
  for (int a = 0; a <= PS; ++a)
    for (int i = 0; i < 2; ++i) in.xs[a][i] = dofs[k++];
  for (int b = 0; b <= PM; ++b)
    for (int i = 0; i < 2; ++i) in.xm[b][i] = dofs[k++];
  in.eta0 = eta0;
  in.eta1 = eta1;
  in.xi_guess = 0.5 * (m.knots[PM - 1] + m.knots[PM]);
  for (int a = 0; a <= PS; ++a) gap[a] = 0.0, weight[a] = 0.0;
  if (slip) {
    in.xi_old = xi_old;
    for (int a = 0; a <= PS; ++a) slip[a] = 0.0;
  }
  const bool ok = contact::segment_contact<PS, PM, T>(in, 6, gap, slip, weight);
  ASSERT_TRUE(ok);
}

std::vector<double> configuration(const Span& s, const Span& m, double lift, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::vector<double> d;
  for (int a = 0; a <= PS; ++a)
    d.push_back(s.greville[a] + (seed ? u(gen) : 0.0)), d.push_back(lift + (seed ? u(gen) : 0.0));
  for (int b = 0; b <= PM; ++b)
    d.push_back(m.greville[b] + (seed ? u(gen) : 0.0)), d.push_back(seed ? u(gen) : 0.0);
  return d;
}

TEST(MortarGap, FlatOffsetGivesTheOffsetTimesTheMortarWeights) {
  const Span s(PS, 1.0, 0.0), m(PM, 1.3, -0.2);
  const auto d = configuration(s, m, 0.07, 0);
  double gap[PS + 1], w[PS + 1];
  evaluate<double>(s, m, d.data(), 0.1, 0.9, gap, w);
  for (int a = 0; a <= PS; ++a) {
    EXPECT_GT(w[a], 0.0);
    EXPECT_NEAR(gap[a], 0.07 * w[a], 1e-15);
  }
}

TEST(MortarGap, AutomaticDerivativesEqualFiniteDifferences) {
  using Fad = Sacado::Fad::SFad<double, nd>;
  const Span s(PS, 1.0, 0.0), m(PM, 1.3, -0.2);
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto d = configuration(s, m, 0.03, seed);
    std::vector<Fad> df(nd);
    for (int k = 0; k < nd; ++k) df[k] = Fad(nd, k, d[k]);
    Fad gap[PS + 1], w[PS + 1];
    evaluate<Fad>(s, m, df.data(), 0.15, 0.85, gap, w);
    const double h = 1e-6;
    for (int k = 0; k < nd; ++k) {
      auto dp = d, dm = d;
      dp[k] += h;
      dm[k] -= h;
      double gp[PS + 1], gm[PS + 1], wp[PS + 1], wm[PS + 1];
      evaluate<double>(s, m, dp.data(), 0.15, 0.85, gp, wp);
      evaluate<double>(s, m, dm.data(), 0.15, 0.85, gm, wm);
      for (int a = 0; a <= PS; ++a) {
        EXPECT_NEAR(gap[a].dx(k), (gp[a] - gm[a]) / (2 * h), 1e-8)
            << "seed " << seed << " dof " << k;
        EXPECT_NEAR(w[a].dx(k), (wp[a] - wm[a]) / (2 * h), 1e-8);
      }
    }
  }
}

TEST(MortarGap, SecondDerivativesEqualFiniteDifferencesOfTheFirst) {
  // Nested AD: the Hessian of the weighted gap (the geometric contact stiffness).
  constexpr int n = nd;
  using Inner = Sacado::Fad::SFad<double, n>;
  using Outer = Sacado::Fad::SFad<Inner, n>;
  const Span s(PS, 1.0, 0.0), m(PM, 1.3, -0.2);
  const auto d = configuration(s, m, 0.03, 7);
  auto first = [&](const std::vector<double>& x, int a) {
    using Fad = Sacado::Fad::SFad<double, n>;
    std::vector<Fad> f(n);
    for (int k = 0; k < n; ++k) f[k] = Fad(n, k, x[k]);
    Fad gap[PS + 1], w[PS + 1];
    evaluate<Fad>(s, m, f.data(), 0.2, 0.7, gap, w);
    return gap[a];
  };
  std::vector<Outer> x(n);
  for (int k = 0; k < n; ++k) x[k] = Outer(n, k, Inner(n, k, d[k]));
  Outer gap[PS + 1], w[PS + 1];
  evaluate<Outer>(s, m, x.data(), 0.2, 0.7, gap, w);
  const double h = 1e-6;
  for (int j : {0, 3, 7, 12}) {
    auto dp = d, dm = d;
    dp[j] += h;
    dm[j] -= h;
    const auto gp = first(dp, 1), gm = first(dm, 1);
    for (int k = 0; k < n; ++k)
      EXPECT_NEAR(gap[1].dx(k).dx(j), (gp.dx(k) - gm.dx(k)) / (2 * h), 1e-6) << k << "," << j;
  }
}

TEST(MortarSlip, RigidMotionOfBothBodiesGivesTheSameSlipAsAtRest) {
  // Frame indifference: translating and rotating the slave and master together leaves the
  // convective slip (ξ − ξₙ)‖c′‖ and the gap unchanged.
  const Span s(PS, 1.0, 0.0), m(PM, 1.3, -0.2);
  const auto d = configuration(s, m, 0.03, 5);
  double gap[PS + 1], w[PS + 1], slip[PS + 1];
  evaluate<double>(s, m, d.data(), 0.15, 0.85, gap, w, slip);
  const double c = std::cos(0.4), sn = std::sin(0.4);
  auto r = d;
  for (size_t k = 0; k < d.size(); k += 2) {
    r[k] = c * d[k] - sn * d[k + 1] + 0.3;
    r[k + 1] = sn * d[k] + c * d[k + 1] - 0.7;
  }
  // The parameterization moves with the bodies: ξ is a material label on the master.
  double gr[PS + 1], wr[PS + 1], sr[PS + 1];
  evaluate<double>(s, m, r.data(), 0.15, 0.85, gr, wr, sr);
  for (int a = 0; a <= PS; ++a) {
    EXPECT_NEAR(sr[a], slip[a], 1e-12);
    EXPECT_NEAR(gr[a], gap[a], 1e-12);
    EXPECT_NEAR(wr[a], w[a], 1e-12);
  }
}

TEST(MortarSlip, FirstAndSecondDerivativesEqualFiniteDifferences) {
  constexpr int n = nd;
  using Inner = Sacado::Fad::SFad<double, n>;
  using Outer = Sacado::Fad::SFad<Inner, n>;
  const Span s(PS, 1.0, 0.0), m(PM, 1.3, -0.2);
  const auto d = configuration(s, m, 0.03, 11);
  auto first = [&](const std::vector<double>& x, Inner* out) {
    std::vector<Inner> f(n);
    for (int k = 0; k < n; ++k) f[k] = Inner(n, k, x[k]);
    Inner gap[PS + 1], w[PS + 1];
    evaluate<Inner>(s, m, f.data(), 0.2, 0.7, gap, w, out);
  };
  auto value = [&](const std::vector<double>& x, double* out) {
    double gap[PS + 1], w[PS + 1];
    evaluate<double>(s, m, x.data(), 0.2, 0.7, gap, w, out);
  };
  std::vector<Outer> x(n);
  for (int k = 0; k < n; ++k) x[k] = Outer(n, k, Inner(n, k, d[k]));
  Outer gap[PS + 1], w[PS + 1], slip[PS + 1];
  evaluate<Outer>(s, m, x.data(), 0.2, 0.7, gap, w, slip);
  const double h = 1e-6;
  double max_slip = 0.0;
  for (int j = 0; j < n; ++j) {
    auto dp = d, dm = d;
    dp[j] += h;
    dm[j] -= h;
    double sp[PS + 1], sm[PS + 1];
    value(dp, sp);
    value(dm, sm);
    Inner fp[PS + 1], fm[PS + 1];
    first(dp, fp);
    first(dm, fm);
    for (int a = 0; a <= PS; ++a) {
      max_slip = std::max(max_slip, std::abs(slip[a].val().val()));
      EXPECT_NEAR(slip[a].dx(j).val(), (sp[a] - sm[a]) / (2 * h), 1e-8) << a << "," << j;
      for (int k = 0; k < n; ++k)
        EXPECT_NEAR(slip[a].dx(k).dx(j), (fp[a].dx(k) - fm[a].dx(k)) / (2 * h), 1e-6)
            << a << ": " << k << "," << j;
    }
  }
  EXPECT_GT(max_slip, 1e-3);  // the configuration does slip
}

// The mortar kernel differentiates a point in its reduced variables y = (p, p′, c⁽ᵏ⁾(ξ))
// (point_contact_reduced: g_N and the slip in z = (p, c⁽ᵏ⁾) by nested SFad, dΓ = w‖p′‖ in
// closed form, joined by the product rule, ReducedPoint); by the chain rule through ∂y/∂x its
// gradients and Hessians of N_a G, N_a Sl and N_a W are those of point_contact's gap[a],
// slip[a] and weight[a] in the 2(PS+1) + 2(PM+1) control-point coordinates (nested SFad
// there): equal to round-off (1e-12 relative).
TEST(MortarGap, ReducedVariablesGiveTheSameDerivativesAsTheCoordinates) {
  constexpr int n = nd, nr = 4 + 2 * (PM + 1), nz = nr - 2;
  using Inner = Sacado::Fad::SFad<double, n>;
  using Outer = Sacado::Fad::SFad<Inner, n>;
  using RInner = Sacado::Fad::SFad<double, nz>;
  using ROuter = Sacado::Fad::SFad<RInner, nz>;
  const Span s(PS, 1.0, 0.0), m(PM, 1.3, -0.2);
  const auto d = configuration(s, m, 0.03, 13);
  for (double eta : {0.21, 0.5, 0.83}) {
    contact::PointInput<PS, PM, Outer> full;
    contact::PointInput<PS, PM, double> plain;
    for (auto* in : {&full.knots_s, &plain.knots_s}) *in = s.knots;
    for (auto* in : {&full.knots_m, &plain.knots_m}) *in = m.knots;
    int k = 0;
    for (int a = 0; a <= PS; ++a)
      for (int i = 0; i < 2; ++i, ++k) {
        full.xs[a][i] = Outer(n, k, Inner(n, k, d[k]));
        plain.xs[a][i] = d[k];
      }
    for (int b = 0; b <= PM; ++b)
      for (int i = 0; i < 2; ++i, ++k) {
        full.xm[b][i] = Outer(n, k, Inner(n, k, d[k]));
        plain.xm[b][i] = d[k];
      }
    full.eta = plain.eta = eta;
    full.weight = plain.weight = 0.4;
    full.xi_start = plain.xi_start = 0.5 * (m.knots[PM - 1] + m.knots[PM]);
    full.with_slip = plain.with_slip = true;
    full.xi_old = plain.xi_old = 0.3;
    Outer gap[PS + 1] = {}, slip[PS + 1] = {}, w[PS + 1] = {};
    ASSERT_TRUE((contact::point_contact<PS, PM, Outer>(full, gap, slip, w)));
    auto seed = [](int r, double x) { return ROuter(nz, r, RInner(nz, r, x)); };
    double Ns[PS + 1], ys[PS + 1][2], ym[PM + 1][PM + 1];
    contact::ReducedPoint<ROuter> pt;
    ASSERT_TRUE((contact::point_contact_reduced<PS, PM, ROuter>(plain, seed, Ns, ys, ym, pt)));
    // ∂y/∂x, dense.
    double A[nr][n] = {};
    for (int a = 0; a <= PS; ++a)
      for (int i = 0; i < 2; ++i) A[i][2 * a + i] = ys[a][0], A[2 + i][2 * a + i] = ys[a][1];
    for (int b = 0; b <= PM; ++b)
      for (int i = 0; i < 2; ++i)
        for (int q = 0; q <= PM; ++q) A[4 + 2 * q + i][2 * (PS + 1) + 2 * b + i] = ym[b][q];
    // The three point scalars in y: value, ∂/∂y_r, ∂²/∂y_r∂y_q (W: p′ only).
    struct Scalar {
      std::function<double()> v;
      std::function<double(int)> d1;
      std::function<double(int, int)> d2;
    };
    const ROuter one = 1.0;  // W itself as 1 · W
    const Scalar G{[&] { return pt.W * pt.value(pt.g); }, [&](int r) { return pt.first(pt.g, r); },
                   [&](int r, int q) { return pt.second(pt.g, r, q); }};
    const Scalar Sl{[&] { return pt.W * pt.value(pt.s); }, [&](int r) { return pt.first(pt.s, r); },
                    [&](int r, int q) { return pt.second(pt.s, r, q); }};
    const Scalar W{[&] { return pt.W; }, [&](int r) { return pt.first(one, r); },
                   [&](int r, int q) { return pt.second(one, r, q); }};
    for (int a = 0; a <= PS; ++a) {
      for (const auto& [x, y] : {std::pair<const Outer&, const Scalar&>{gap[a], G},
                                 std::pair<const Outer&, const Scalar&>{slip[a], Sl},
                                 std::pair<const Outer&, const Scalar&>{w[a], W}}) {
        EXPECT_NEAR(x.val().val(), Ns[a] * y.v(), 1e-14);
        double scale1 = 0.0, scale2 = 0.0;
        for (int v = 0; v < n; ++v) {
          scale1 = std::max(scale1, std::abs(x.dx(v).val()));
          for (int u = 0; u < n; ++u) scale2 = std::max(scale2, std::abs(x.dx(v).dx(u)));
        }
        for (int v = 0; v < n; ++v) {
          double g = 0.0;
          for (int r = 0; r < nr; ++r) g += A[r][v] * y.d1(r);
          EXPECT_NEAR(x.dx(v).val(), Ns[a] * g, 1e-12 * scale1) << eta << " " << a << " " << v;
          for (int u = 0; u < n; ++u) {
            double h = 0.0;
            for (int r = 0; r < nr; ++r)
              for (int q = 0; q < nr; ++q) h += A[r][v] * y.d2(r, q) * A[q][u];
            EXPECT_NEAR(x.dx(v).dx(u), Ns[a] * h, 1e-12 * scale2) << eta << " " << a;
          }
        }
      }
    }
  }
}

}  // namespace
