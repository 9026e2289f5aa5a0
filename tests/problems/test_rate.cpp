// The rate effect of the sliding test (issue 15, DESIGN.md §1.4): the viscosity is a material
// constant, η(θ₀) = 10⁻² µs × μ_ov (Table 1 with its T₀ = 1 µs), while the scene's time line is
// in T₀ = L₀/v̄_T of its own velocity. So the Deborah number τ/T₀ (τ = η/μ_ov = 0.01 µs) grows
// with v̄_T, and the friction from the bulk hysteresis with it; elastic bodies, quasi-static,
// see the same problem at every velocity. Scene: the default unilateral cosine pair with cubic
// 8 × 5 elements per body, friction 0.2, 0.5 T₀ of dragging averaged over its last 0.3 T₀.
// Asserted:
// - elastic bodies: k̄_m equal at v̄_T = 1 and 100 m/s to 1e-6 (measured: the 12 digits printed);
// - viscoelastic bodies: k̄_m differs between 1 and 100 m/s (measured 0.292 and 0.638; asserted:
//   by more than 20 %);
// - the limits: at v̄_T = 10⁶ m/s (τ/T₀ = 10⁴) k̄_m within 2e-3 of the elastic bodies with the
//   instantaneous moduli μ_oe + μ_ov, κ_oe + κ_ov (measured 4.9e-4), and its distance there a
//   tenth or less of that at 10⁵ m/s (measured 4.9e-3: first order in T₀/τ); at v̄_T = 10⁻² m/s
//   (τ/T₀ = 10⁻⁵) within 1e-2 of the elastic bodies with the relaxed moduli μ_oe and
//   κ_oe + κ_ov, since the flow is deviatoric (measured 3.7e-3). The relaxed side does not get
//   closer at lower velocities (3.0e-3 at 10⁻³ m/s): its floor is the step history, which the
//   halvings of issue 14 make differ between the two runs (the elastic run alone moves by 9e-3
//   between Δt = 0.02 and 0.01 T₀).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "run_sliding_scene.hpp"

namespace {

std::string scene(double velocity, const std::string& material) {
  return R"(
roughness: {type: unilateral}
sample:
  slave:  {degree: 3, elements: [8, 5]}
  master: {degree: 3, elements: [8, 5]}
loading: {velocity: )" +
         std::to_string(velocity) + R"(, ramp_steps: 10, drag_time: 0.5, time_step: 0.02}
averaging: {start: 0.2, duration: 0.3}
contact: {friction: 0.2}
solver: {newton: {relative_tolerance: 1.0e-8}}
)" + material;
}

// Elastic bodies (μ_ov = 0) with the viscoelastic default's instantaneous or relaxed moduli:
// slave μ_oe = 5, μ_ov = 25, κ_oe = 60, κ_ov = 300; master ⅛ of each.
const std::string instantaneous = R"(material:
  slave: {mu_oe: 30.0, kappa_oe: 360.0, mu_ov: 0.0}
  master: {mu_oe: 3.75, kappa_oe: 45.0, mu_ov: 0.0}
)";
const std::string relaxed = R"(material:
  slave: {mu_oe: 5.0, kappa_oe: 360.0, mu_ov: 0.0}
  master: {mu_oe: 0.625, kappa_oe: 45.0, mu_ov: 0.0}
)";

double k_m(double velocity, const std::string& material) {
  const auto r = slipscale::testing::run_sliding_yaml(scene(velocity, material));
  const double k = r.averages.at("k_m");
  std::printf("v = %g m/s %s: k_m %.12f\n", velocity, material.empty() ? "viscoelastic" : "elastic",
              k);
  return k;
}

double distance(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

TEST(Rate, ElasticBodiesAreRateIndependentAndViscoelasticOnesAreNot) {
  const double e1 = k_m(1.0, instantaneous), e100 = k_m(100.0, instantaneous);
  EXPECT_NEAR(e1, e100, 1e-6 * e1);
  const double v1 = k_m(1.0, ""), v100 = k_m(100.0, "");
  EXPECT_GT(distance(v100, v1), 0.2);
}

TEST(Rate, FastSlidingApproachesTheInstantaneousModuli) {
  const double elastic = k_m(10.0, instantaneous);
  const double d5 = distance(k_m(1e5, ""), elastic), d6 = distance(k_m(1e6, ""), elastic);
  std::printf("distance to the instantaneous elastic run: %.3e at 1e5 m/s, %.3e at 1e6 m/s\n", d5,
              d6);
  EXPECT_LT(d6, 2e-3);
  EXPECT_LT(d6, 0.12 * d5);  // first order in T₀/τ: a tenth per decade, 20 % slack
}

TEST(Rate, SlowSlidingApproachesTheRelaxedModuli) {
  const double elastic = k_m(10.0, relaxed);
  const double d = distance(k_m(1e-2, ""), elastic);
  std::printf("distance to the relaxed elastic run at 1e-2 m/s: %.3e\n", d);
  EXPECT_LT(d, 1e-2);
}

}  // namespace
