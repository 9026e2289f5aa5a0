// Elastic Ogden branch: zero stress and energy at rest; P = ∂ψ/∂F and ∂P/∂F against finite
// differences; objectivity; small-strain moduli; smoothness across the equal-eigenvalue series.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "material/elastic_ogden.hpp"
#include "material/kinematics.hpp"

namespace {

using slipscale::material::ElasticOgden;

struct Mat2 {
  double a[2][2];
};

void cauchy_green(const Mat2& F, double c[3]) {
  slipscale::material::right_cauchy_green(F.a, c);
}

double energy(const ElasticOgden& m, const Mat2& F) {
  double c[3];
  cauchy_green(F, c);
  return m.energy(c);
}

// First Piola–Kirchhoff stress P = F S.
Mat2 piola(const ElasticOgden& m, const Mat2& F) {
  double c[3];
  cauchy_green(F, c);
  ElasticOgden::Response r;
  m.response(c, r);
  Mat2 P{};
  slipscale::material::first_piola(F.a, r.S, P.a);
  return P;
}

// Tangent A_iJkL = ∂P_iJ/∂F_kL from S, 𝔻 (the element's formula), at F.
double tangent(const ElasticOgden& m, const Mat2& F, int i, int J, int k, int L) {
  double c[3];
  cauchy_green(F, c);
  ElasticOgden::Response r;
  m.response(c, r);
  const double S[2][2] = {{r.S[0], r.S[2]}, {r.S[2], r.S[1]}};
  // δE (Voigt 11, 22, 2·12) from δF = e_k ⊗ e_L: δE_IJ = ½(F_kI δ_LJ + F_kJ δ_LI).
  auto dE = [&](int kk, int LL, double out[3]) {
    out[0] = (LL == 0) ? F.a[kk][0] : 0.0;
    out[1] = (LL == 1) ? F.a[kk][1] : 0.0;
    out[2] = (LL == 1 ? F.a[kk][0] : 0.0) + (LL == 0 ? F.a[kk][1] : 0.0);
  };
  double e[3];
  dE(k, L, e);
  double dS[3];
  for (int I = 0; I < 3; ++I) dS[I] = r.D[I][0] * e[0] + r.D[I][1] * e[1] + r.D[I][2] * e[2];
  const double dSm[2][2] = {{dS[0], dS[2]}, {dS[2], dS[1]}};
  // δP = δF S + F δS
  return (i == k ? S[L][J] : 0.0) + F.a[i][0] * dSm[0][J] + F.a[i][1] * dSm[1][J];
}

std::vector<Mat2> random_deformations(int n) {
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::vector<Mat2> out;
  while (static_cast<int>(out.size()) < n) {
    Mat2 F{{{1 + u(gen), u(gen)}, {u(gen), 1 + u(gen)}}};
    if (F.a[0][0] * F.a[1][1] - F.a[0][1] * F.a[1][0] > 0.3) out.push_back(F);
  }
  return out;
}

// Reference: nested Sacado forward AD of the templated energy.
ElasticOgden::Response response_by_ad(const ElasticOgden& m, const double c[3]) {
  using Inner = Sacado::Fad::SFad<double, 3>;
  using Outer = Sacado::Fad::SFad<Inner, 3>;
  Outer x[3];
  for (int i = 0; i < 3; ++i) x[i] = Outer(3, i, Inner(3, i, c[i]));
  const Outer psi = m.energy(x);
  ElasticOgden::Response r;
  r.psi = psi.val().val();
  const double fs[3] = {2.0, 2.0, 1.0};
  for (int i = 0; i < 3; ++i) {
    r.S[i] = fs[i] * psi.dx(i).val();
    for (int j = 0; j < 3; ++j) r.D[i][j] = fs[i] * fs[j] * psi.dx(i).dx(j);
  }
  return r;
}

TEST(ElasticOgden, ClosedFormResponseEqualsNestedAutomaticDifferentiation) {
  ElasticOgden m;
  std::vector<std::array<double, 3>> cs = {{1.0, 1.0, 0.0},        {1.2, 1.2, 0.0},
                                           {1.1, 1.1 + 1e-9, 0.0}, {1.0, 0.9, 0.01},
                                           {0.7, 1.4, 0.3},        {1.05, 1.0, 0.02}};
  for (const Mat2& F : random_deformations(20)) {
    std::array<double, 3> c;
    cauchy_green(F, c.data());
    cs.push_back(c);
  }
  for (const auto& c : cs) {
    ElasticOgden::Response a;
    m.response(c.data(), a);
    const auto b = response_by_ad(m, c.data());
    EXPECT_NEAR(a.psi, b.psi, 1e-13);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(a.S[i], b.S[i], 1e-11 * std::max(1.0, std::abs(b.S[i])));
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(a.D[i][j], b.D[i][j], 1e-9 * std::max(1.0, std::abs(b.D[i][j])))
            << "c = " << c[0] << " " << c[1] << " " << c[2];
    }
  }
}

TEST(ElasticOgden, OgdenSeriesIsNormalized) {
  ElasticOgden m;
  double s = 0.0;
  for (int p = 0; p < 3; ++p) s += 0.5 * m.ogden.gamma[p] * m.ogden.beta[p];
  EXPECT_NEAR(s, 1.0, 1e-5);
}

TEST(ElasticOgden, ZeroStressAndEnergyAtRest) {
  ElasticOgden m;
  const double c[3] = {1.0, 1.0, 0.0};
  ElasticOgden::Response r;
  m.response(c, r);
  EXPECT_NEAR(r.psi, 0.0, 1e-14);
  for (double s : r.S) EXPECT_NEAR(s, 0.0, 1e-13);
}

TEST(ElasticOgden, SmallStrainModuliAreKappaAndMu) {
  ElasticOgden m;
  m.mu = 5.0;
  m.kappa = 60.0;
  const double c[3] = {1.0, 1.0, 0.0};
  ElasticOgden::Response r;
  m.response(c, r);
  const double lam = m.kappa - 2.0 * m.mu / 3.0;
  // The series constants are normalized to 1 to 6 digits (Reese & Govindjee 1998b).
  EXPECT_NEAR(r.D[0][0], lam + 2 * m.mu, 1e-4);
  EXPECT_NEAR(r.D[1][1], lam + 2 * m.mu, 1e-4);
  EXPECT_NEAR(r.D[0][1], lam, 1e-4);
  EXPECT_NEAR(r.D[2][2], m.mu, 1e-4);
  EXPECT_NEAR(r.D[0][2], 0.0, 1e-12);
}

TEST(ElasticOgden, StressIsEnergyDerivative) {
  ElasticOgden m;
  const double h = 1e-6;
  for (const Mat2& F : random_deformations(20)) {
    const Mat2 P = piola(m, F);
    for (int i = 0; i < 2; ++i)
      for (int J = 0; J < 2; ++J) {
        Mat2 Fp = F, Fm = F;
        Fp.a[i][J] += h;
        Fm.a[i][J] -= h;
        const double fd = (energy(m, Fp) - energy(m, Fm)) / (2 * h);
        EXPECT_NEAR(P.a[i][J], fd, 1e-7 * std::max(1.0, std::abs(fd)));
      }
  }
}

TEST(ElasticOgden, TangentIsStressDerivative) {
  ElasticOgden m;
  const double h = 1e-6;
  for (const Mat2& F : random_deformations(20)) {
    for (int k = 0; k < 2; ++k)
      for (int L = 0; L < 2; ++L) {
        Mat2 Fp = F, Fm = F;
        Fp.a[k][L] += h;
        Fm.a[k][L] -= h;
        const Mat2 Pp = piola(m, Fp), Pm = piola(m, Fm);
        for (int i = 0; i < 2; ++i)
          for (int J = 0; J < 2; ++J) {
            const double fd = (Pp.a[i][J] - Pm.a[i][J]) / (2 * h);
            const double an = tangent(m, F, i, J, k, L);
            EXPECT_NEAR(an, fd, 1e-7 * std::max(1.0, std::abs(fd)));
          }
      }
  }
}

TEST(ElasticOgden, Objectivity) {
  ElasticOgden m;
  for (const Mat2& F : random_deformations(10))
    for (double th : {0.3, 1.2, -2.5}) {
      const Mat2 Q{{{std::cos(th), -std::sin(th)}, {std::sin(th), std::cos(th)}}};
      Mat2 QF{};
      for (int i = 0; i < 2; ++i)
        for (int J = 0; J < 2; ++J) QF.a[i][J] = Q.a[i][0] * F.a[0][J] + Q.a[i][1] * F.a[1][J];
      EXPECT_NEAR(energy(m, QF), energy(m, F), 1e-12);
      const Mat2 P = piola(m, F), PQ = piola(m, QF);
      for (int i = 0; i < 2; ++i)
        for (int J = 0; J < 2; ++J)
          EXPECT_NEAR(PQ.a[i][J], Q.a[i][0] * P.a[0][J] + Q.a[i][1] * P.a[1][J], 1e-12);
    }
}

TEST(ElasticOgden, SmoothAcrossTheEqualEigenvalueSeries) {
  // D/m² = 1e-2 switches between the series and the closed form: stress and tangent agree
  // on both sides to round-off level.
  ElasticOgden m;
  const double mhalf = 1.1;
  auto at = [&](double ratio) {
    const double d = std::sqrt(ratio) * mhalf;  // (C11 − C22)/2 with C12 = 0
    const double c[3] = {mhalf + d, mhalf - d, 0.0};
    ElasticOgden::Response r;
    m.response(c, r);
    return r;
  };
  const auto below = at(1e-2 * (1 - 1e-12)), above = at(1e-2 * (1 + 1e-12));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(below.S[i], above.S[i], 1e-12);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(below.D[i][j], above.D[i][j], 1e-9);
  }
  EXPECT_NEAR(below.psi, above.psi, 1e-13);
}

}  // namespace
