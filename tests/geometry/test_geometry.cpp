// Rough profiles and patches: exact RMS, periodicity, reproducibility; surface interpolation
// and the touching configuration of the sample.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/sample.hpp"

namespace {

using namespace slipscale::geometry;

// Sampled RMS: the trapezoid rule on N > 2 k_max equispaced points is exact for trigonometric
// polynomials, so it checks the Parseval value independently.
double sampled_rms(const FourierProfile& z, int n) {
  double s = 0.0, m = 0.0;
  for (int i = 0; i < n; ++i) m += z(z.length() * i / n);
  m /= n;
  for (int i = 0; i < n; ++i) s += std::pow(z(z.length() * i / n) - m, 2);
  return std::sqrt(s / n);
}

TEST(Profiles, RandomProfileHasRequestedRmsAndIsPeriodic) {
  for (double L : {10.0, 30.0, 50.0}) {
    const auto z = FourierProfile::random_self_affine(L, 2.5, 0.75, 0.8, 17);
    EXPECT_NEAR(z.rms(), 0.75, 1e-12);
    EXPECT_NEAR(sampled_rms(z, 4096), 0.75, 1e-12);
    EXPECT_NEAR(z(0.0), z(L), 1e-12);
    EXPECT_NEAR(z.derivative(0.0), z.derivative(L), 1e-10);
    EXPECT_EQ(static_cast<int>(z.modes().size()), static_cast<int>(std::floor(L / 2.5 + 1e-9)));
  }
}

TEST(Profiles, SameSeedSameProfileOtherSeedOther) {
  const auto a = FourierProfile::random_self_affine(20.0, 2.5, 1.0, 0.8, 5);
  const auto b = FourierProfile::random_self_affine(20.0, 2.5, 1.0, 0.8, 5);
  const auto c = FourierProfile::random_self_affine(20.0, 2.5, 1.0, 0.8, 6);
  double dab = 0.0, dac = 0.0;
  for (int i = 0; i < 100; ++i) {
    const double x = 0.2 * i;
    dab = std::max(dab, std::abs(a(x) - b(x)));
    dac = std::max(dac, std::abs(a(x) - c(x)));
  }
  EXPECT_EQ(dab, 0.0);
  EXPECT_GT(dac, 0.1);
}

TEST(Profiles, CosineDefaultsAndErrors) {
  const auto z = FourierProfile::cosine(10.0, 10.0, 1.5, -1.0);
  EXPECT_NEAR(z.rms(), 1.5, 1e-14);
  EXPECT_NEAR(sampled_rms(z, 64), 1.5, 1e-13);
  EXPECT_NEAR(z(0.0), -std::sqrt(2.0) * 1.5, 1e-14);
  EXPECT_NEAR(z.min(), -std::sqrt(2.0) * 1.5, 1e-12);
  EXPECT_NEAR(z.max(), std::sqrt(2.0) * 1.5, 1e-12);
  EXPECT_THROW(FourierProfile::cosine(10.0, 3.0, 1.0, 1.0), std::invalid_argument);
}

TEST(Patch, BoundaryRowInterpolatesTheProfileAtGrevillePoints) {
  const auto z = FourierProfile::cosine(10.0, 10.0, 1.5, -1.0);
  for (int P = 1; P <= 4; ++P) {
    Patch p(P, 15, 9, 10.0, FaceShape{z, 2.0}, FaceShape{FourierProfile::flat(10.0), 8.0});
    for (int i = 0; i < p.num_cp_x(); ++i) {
      const double g = p.kx().greville(i);
      EXPECT_NEAR(p.map(g, 0.0).y, 2.0 + z(g), 1e-12);
      EXPECT_NEAR(p.map(g, 1.0).y, 8.0, 1e-12);
    }
    // Interior rows blend linearly: y(ξ, η) = S0(ξ)(1 − η) + S1 η.
    for (double xi : {0.3, 4.1, 9.7})
      for (double eta : {0.25, 0.6}) {
        const double s0 = p.map(xi, 0.0).y;
        EXPECT_NEAR(p.map(xi, eta).y, s0 * (1 - eta) + 8.0 * eta, 1e-12);
      }
  }
}

TEST(Sample, SlaveTouchesMasterAtItsLowestPoint) {
  for (const char* type : {"flat", "unilateral", "bilateral", "random"}) {
    SampleSpec spec;
    spec.roughness.type = type;
    const Sample s = build_sample(spec);
    ASSERT_EQ(s.bodies.size(), 2u);
    EXPECT_NEAR(s.slave_offset + s.slave_surface.min(), s.master_surface.max(), 1e-12) << type;
    EXPECT_NEAR(s.bodies[0].map(0.0, 1.0).y - s.slave_offset, spec.height, 1e-12);
    EXPECT_NEAR(s.bodies[1].map(0.0, 0.0).y, -spec.height, 1e-12);
  }
}

TEST(Sample, RandomRoughnessHalvesTheRmsAndIsSeeded) {
  SampleSpec spec;
  spec.length = 30.0;
  spec.roughness.type = "random";
  spec.roughness.seed = 9;
  const Sample s = build_sample(spec);
  EXPECT_NEAR(s.slave_surface.rms(), 0.5 * spec.roughness.rms, 1e-12);
  EXPECT_NEAR(s.master_surface.rms(), 0.5 * spec.roughness.rms / spec.roughness.master_ratio,
              1e-12);
}

}  // namespace
