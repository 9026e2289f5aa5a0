// The sliding test end to end on small samples: a flat interface slides with k̄_m = k̄_d = k₀;
// with unilateral elastic roughness the response is periodic in the slip distance with period
// L (periodic embedding: the slave slides over more than 3 L of master images); the identities
// γ̄⁽¹⁾ + γ̄⁽²⁾ = 1 and k̄_d ≈ k̄_m hold; the same answer on one and two ranks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "problems/sliding.hpp"

namespace {

using namespace slipscale;

problems::SlidingResult run(const std::string& yaml) {
  auto comm = Tpetra::getDefaultComm();
  const auto scene = io::parse_scene(yaml, "test.yaml");
  auto r = problems::run_sliding(scene, comm, nullptr);
  EXPECT_TRUE(r.converged) << r.message;
  return r;
}

TEST(Sliding, FlatInterfaceSlidesWithTheMicroscopicFrictionCoefficient) {
  const auto r = run(R"(
roughness: {type: flat}
sample:
  slave:  {degree: 2, elements: [6, 2]}
  master: {degree: 3, elements: [5, 2]}
material: {slave: {mu_oe: 5.0, mu_ov: 0.0}, master: {mu_ov: 0.0}}
loading: {ramp_steps: 2, drag_time: 1.0, time_step: 0.1}
averaging: {start: 0.5, duration: 0.5}
contact: {friction: 0.3}
solver: {newton: {relative_tolerance: 1.0e-10}}
)");
  ASSERT_FALSE(r.averages.empty());
  EXPECT_NEAR(r.averages.at("k_m"), 0.3, 1e-6);
  EXPECT_NEAR(r.averages.at("k_d"), 0.3, 1e-6);
  EXPECT_NEAR(r.averages.at("V1") + r.averages.at("V2"), 0.0, 1e-12);  // elastic: all friction
  EXPECT_NEAR(r.identities.at("gamma_sum"), 1.0, 1e-12);
  EXPECT_NEAR(r.averages.at("gamma1"), 0.5, 1e-9);  // γ⁽¹⁾ = 0.5 of 𝓕, nothing else
  // Once the whole interface slips, every step: the reaction on the outer face is k₀ t̄_N.
  int checked = 0;
  for (const auto& s : r.steps)
    if (s.dragging && s.t_drag > 0.45) {
      EXPECT_NEAR(s.k_m, 0.3, 1e-8) << "t_drag " << s.t_drag;
      EXPECT_NEAR(s.normal_force, 1.0, 1e-8);
      ++checked;
    }
  EXPECT_GE(checked, 5);
}

TEST(Sliding, UnilateralElasticResponseIsPeriodicInTheSlipDistance) {
  // Elastic bodies, a periodic mesh moved by whole periods: after the start-up transient, k̄_m
  // repeats with period L in the slip distance, i.e. with period T₀ in dragging time.
  // Frictionless: with k₀ > 0 this coarse elastic pair has stick–slip snap-throughs on which
  // quasi-static Newton fails (the viscoelastic default regularizes them).
  const auto r = run(R"(
roughness: {type: unilateral}
sample:
  slave:  {degree: 3, elements: [10, 4]}
  master: {degree: 3, elements: [10, 4]}
material: {slave: {mu_oe: 5.0, mu_ov: 0.0}, master: {mu_ov: 0.0}}
loading: {ramp_steps: 10, drag_time: 4.0, time_step: 0.05}
averaging: {start: 2.0, duration: 2.0}
contact: {friction: 0.0}
solver: {newton: {relative_tolerance: 1.0e-10}}
)");
  ASSERT_FALSE(r.steps.empty());
  EXPECT_GT(r.steps.back().slip, 3.0 * 10.0);  // more than 3 L over the master's images
  // Compare k_m over the third and fourth periods, step by step (the same phase).
  std::vector<double> p3, p4;
  for (const auto& s : r.steps) {
    if (!s.dragging) continue;
    const double tau = s.t_drag;  // T₀ = 1
    if (tau > 2.0 + 1e-9 && tau <= 3.0 + 1e-9) p3.push_back(s.k_m);
    if (tau > 3.0 + 1e-9 && tau <= 4.0 + 1e-9) p4.push_back(s.k_m);
  }
  ASSERT_EQ(p3.size(), p4.size());
  ASSERT_FALSE(p3.empty());
  double diff = 0.0;
  for (size_t i = 0; i < p3.size(); ++i) diff = std::max(diff, std::abs(p3[i] - p4[i]));
  const double p2p3 =
      *std::max_element(p3.begin(), p3.end()) - *std::min_element(p3.begin(), p3.end());
  const double p2p4 =
      *std::max_element(p4.begin(), p4.end()) - *std::min_element(p4.begin(), p4.end());
  std::printf("k_m: mean %.6f, peak-to-peak %.6e / %.6e, max step difference %.3e\n",
              r.averages.at("k_m"), p2p3, p2p4, diff);
  EXPECT_LT(std::abs(p2p3 - p2p4), 1e-4);
  EXPECT_LT(diff, 1e-4);
  EXPECT_GT(p2p3, 100 * diff);  // the roughness does modulate k_m within a period
  // Frictionless and elastic: nothing dissipates, the mean tangential force over a period
  // vanishes (the rough slave climbs and descends the same), k̄_m ≈ 0.
  EXPECT_NEAR(r.averages.at("k_m"), 0.0, 1e-3);
}

}  // namespace
