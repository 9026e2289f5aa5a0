// A flat interface slides with k̄_m = k̄_d = k₀ (DESIGN.md §5), on one and two ranks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "run_sliding_scene.hpp"

namespace {

using namespace slipscale;

using slipscale::testing::run_sliding_yaml;

TEST(Sliding, FlatInterfaceSlidesWithTheMicroscopicFrictionCoefficient) {
  const auto r = run_sliding_yaml(R"(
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
  // (3.27)₁: γ̄⁽¹⁾ with F̄ = t̄_T v̄_T from the reactions is γ⁽¹⁾ = 0.5 of the frictional power
  // measured at the contact: the reactions and the contact's dissipation agree.
  EXPECT_NEAR(r.averages.at("gamma1_reactions"), 0.5, 1e-6);
  std::printf("k_m %.9f k_d %.9f gamma1 (3.27)_1 %.9f\n", r.averages.at("k_m"),
              r.averages.at("k_d"), r.averages.at("gamma1_reactions"));
  // Once the whole interface slips, every step: the reaction on the outer face is k₀ t̄_N.
  int checked = 0;
  for (const auto& s : r.steps)
    if (s.point.dragging && s.point.t_drag > 0.45) {
      EXPECT_NEAR(s.measures.k_m, 0.3, 1e-8) << "t_drag " << s.point.t_drag;
      EXPECT_NEAR(s.measures.normal_force, 1.0, 1e-8);
      ++checked;
    }
  EXPECT_GE(checked, 5);
}

/// A flat interface under a ramped pressure is compressed uniformly: every slave control point
/// carries p_A = t_N(t), which grows in proportion to the load. The multipliers extrapolated
/// from the last two ramp steps (contact.ramp_multiplier_trend) are then the step's pressures,
/// and from the second step on its first solve meets a tolerance (1e-9 µm) that the penetration
/// of a load increment carried by the penalty, Δt_N/ε_N = 2e-4 µm, exceeds 2e5-fold; without
/// the trend every ramp step needs a second augmentation.
TEST(Sliding, RampMultiplierTrendIsExactForPressuresProportionalToTheLoad) {
  auto scene = [](bool trend) {
    return std::string(R"(
roughness: {type: flat}
sample:
  slave:  {degree: 2, elements: [6, 2]}
  master: {degree: 3, elements: [5, 2]}
material: {slave: {mu_oe: 5.0, mu_ov: 0.0}, master: {mu_ov: 0.0}}
loading: {ramp_steps: 5, drag_time: 0.1, time_step: 0.1}
averaging: {start: 0.0, duration: 0.1}
solver: {newton: {relative_tolerance: 1.0e-12}}
contact: {friction: 0.3, tolerance: 1.0e-9, ramp_multiplier_trend: )") +
           (trend ? "true" : "false") + "}\n";
  };
  for (bool trend : {true, false}) {
    const auto r = run_sliding_yaml(scene(trend));
    int ramp = 0;
    for (const auto& s : r.steps) {
      if (s.point.dragging) continue;
      ++ramp;
      EXPECT_NEAR(s.measures.normal_force, s.point.pressure, 1e-9 * s.point.pressure);
      EXPECT_LE(s.solver.violation, 1e-9);
      if (ramp == 1) continue;  // from λ = 0: the penalty carries the whole load first
      if (trend)
        EXPECT_EQ(s.solver.augmentations, 1) << "ramp step " << ramp;
      else
        EXPECT_GE(s.solver.augmentations, 2) << "ramp step " << ramp;
    }
    EXPECT_EQ(ramp, 5);
  }
}

}  // namespace
