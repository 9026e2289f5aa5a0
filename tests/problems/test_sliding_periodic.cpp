// Periodic embedding with friction (issue 4): an elastic pair with unilateral roughness and
// k₀ = 0.2 slides 3.2 L over the master's images. After the start-up, k̄_m(t) repeats with
// period L in the slip distance: the minimum, maximum and mean of k_m over the second and third
// periods agree (the snap-throughs of the elastic pair are passed by step halving, the same in
// every period, so the periods are compared by their extrema and means, not step by step).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "problems/sliding.hpp"

namespace {

using namespace slipscale;

TEST(SlidingPeriodic, FrictionalUnilateralElasticResponseIsPeriodicInTheSlipDistance) {
  auto comm = Tpetra::getDefaultComm();
  const auto scene = io::parse_scene(R"(
roughness: {type: unilateral}
sample:
  slave:  {degree: 3, elements: [10, 4]}
  master: {degree: 3, elements: [10, 4]}
material: {slave: {mu_oe: 5.0, mu_ov: 0.0}, master: {mu_ov: 0.0}}
loading: {ramp_steps: 10, drag_time: 3.2, time_step: 0.05}
averaging: {start: 1.0, duration: 2.0}
contact: {friction: 0.2}
solver: {newton: {relative_tolerance: 1.0e-10, max_cutbacks: 8}}
)",
                                     "periodic.yaml");
  const auto r = problems::run_sliding(scene, comm, nullptr);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_GT(r.steps.back().point.slip, 3.0 * scene.sample.length);
  auto period = [&](double a, double b) {
    double lo = 1e300, hi = -1e300, sum = 0.0, T = 0.0;
    for (const auto& s : r.steps)
      if (s.point.dragging && s.point.t_drag > a + 1e-9 && s.point.t_drag <= b + 1e-9) {
        lo = std::min(lo, s.measures.k_m), hi = std::max(hi, s.measures.k_m);
        sum += s.measures.k_m * s.point.dt, T += s.point.dt;
      }
    return std::array<double, 3>{lo, hi, sum / T};
  };
  const auto p2 = period(1.0, 2.0), p3 = period(2.0, 3.0);
  std::printf("k_m period 2: [%.10f, %.10f] mean %.10f; period 3: [%.10f, %.10f] mean %.10f\n",
              p2[0], p2[1], p2[2], p3[0], p3[1], p3[2]);
  // The periods agree to round-off (README: 1e-10; measured a few 1e-15).
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p2[i], p3[i], 1e-10);
  EXPECT_GT(p2[1] - p2[0], 1e-3);  // the roughness modulates k_m within a period
  EXPECT_GT(p2[2], 0.2);           // and raises it above k₀ (elastic: all frictional)
  // Elastic bodies: all dissipation is frictional, γ⁽¹⁾ = 0.5 of it is the slave's. With F̄ from
  // the reactions ((3.27)₁) that holds as far as the reactions and the contact's frictional
  // power agree (3.15): 2 %.
  EXPECT_NEAR(r.averages.at("gamma1_reactions"), 0.5, 0.01);
  EXPECT_LT(std::abs(r.identities.at("k_d_vs_k_m")), 0.02);
}

}  // namespace
