// The macroscopic temperature jump in partial contact converges with refinement (issue 12):
// Westergaard's wavy contact (a stiff elastic cosine slave, amplitude A = 0.05√2 µm, period
// λ = 10 µm, on a soft flat master, both 20 µm thick, frictionless, slid by 0.02 T₀) at
// t̄_N = p*/2 and p*/4, quartic B-splines with n = 15, 30, 60 elements per body, k_c = 1e4 (the
// contact itself conducts nearly perfectly: the jump is the constriction of the heat into the
// strips). Reference: westergaard_conduction.hpp (Westergaard's pressure, the conductance
// k_c p, two half-planes, Fourier–Galerkin), itself checked against the closed form of perfect
// contact. Asserted (the figures measured are in docs/verification/constriction.md):
// - the reference: Fourier with k_c = 1e6 within 0.2 % of the closed form, converged in N;
// - at n = 60, ϑ̄_c within 1.5 % of the reference (measured −1.12 % at p*/2, −1.04 % at p*/4)
//   and the contact fraction (integration points, p(x) > 0) within one element of Westergaard's
//   2a/λ (half an element per edge; measured +0.0065 and +0.0067 against 1/60).
// Not asserted, because it does not hold yet (issue 12 stays open): monotone convergence. At
// n = 15 and 30 the errors are −8.8 % and −0.58 % at p*/2 and −1.8 % and −4.7 % at p*/4.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "../problems/run_sliding_scene.hpp"
#include "westergaard_conduction.hpp"

namespace {

using namespace slipscale;

// E* of the pair (plane strain, 1/E* = Σ (1 − ν²)/E) with κ = 12 μ: slave μ = 5, master 5/8.
double p_star(double A, double lambda) {
  double inv = 0.0;
  for (double mu : {5.0, 0.625}) {
    const double k = 12.0 * mu;
    const double E = 9 * k * mu / (3 * k + mu), nu = (3 * k - 2 * mu) / (2 * (3 * k + mu));
    inv += (1 - nu * nu) / E;
  }
  return M_PI / inv * A / lambda;
}

std::string scene(int n, double pressure) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, R"(
name: wavy-conduction
roughness: {type: unilateral, rms: 0.05}
sample:
  height: 20.0
  slave:  {degree: 4, elements: [%d, %d]}
  master: {degree: 4, elements: [%d, %d]}
material: {slave: {mu_oe: 5.0, mu_ov: 0.0}, master: {mu_ov: 0.0}}
contact: {friction: 0.0}
loading: {pressure: %.17g, ramp_steps: 4, drag_time: 0.02, time_step: 0.01}
averaging: {start: 0.0, duration: 0.02}
outputs: {temperature_jump: true}
thermal: {k_c: 1.0e4}
solver: {newton: {relative_tolerance: 1.0e-10}}
)",
                n, 2 * n / 5, n, 2 * n / 5, pressure);
  return buf;
}

TEST(Constriction, ContinuumReference) {
  for (double ratio : {0.5, 0.25}) {
    slipscale::testing::WavyConduction w;
    w.ratio = ratio;
    w.pressure = ratio * p_star(0.05 * std::sqrt(2.0), 10.0);
    w.k_c = 1e6;
    EXPECT_NEAR(w.jump(800), w.jump_perfect(), 2e-3 * w.jump_perfect()) << "ratio " << ratio;
    w.k_c = 1e4;
    EXPECT_NEAR(w.jump(400), w.jump(800), 1e-4 * w.jump(800)) << "ratio " << ratio;
  }
}

TEST(Constriction, TemperatureJumpInPartialContactAgainstTheContinuum) {
  const double lambda = 10.0, ps = p_star(0.05 * std::sqrt(2.0), lambda);
  for (double ratio : {0.5, 0.25}) {
    slipscale::testing::WavyConduction w;
    w.ratio = ratio;
    w.pressure = ratio * ps;
    const double ref = w.jump(800), c_ref = w.contact_fraction();
    std::printf("t_N/p* = %.2f: reference theta_c %.5f K (perfect contact %.5f), 2a/lambda %.5f\n",
                ratio, ref, w.jump_perfect(), c_ref);
    for (int n : {15, 30, 60}) {
      const auto r = slipscale::testing::run_sliding_yaml(scene(n, w.pressure));
      const double theta = r.averages.at("theta_c_macro");
      const double c = r.averages.at("contact_fraction");
      const double nodal = r.averages.at("contact_fraction_nodal");
      const double error = std::abs(theta - ref) / ref;
      std::printf("  n = %2d: theta_c %.5f K (error %+.2f %%), contact fraction %.4f (nodal %.4f)\n",
                  n, theta, 100 * (theta - ref) / ref, c, nodal);
      if (n == 60) {
        EXPECT_LT(error, 0.015);
        EXPECT_LT(std::abs(c - c_ref) * lambda, lambda / n);
      }
    }
  }
}

}  // namespace
