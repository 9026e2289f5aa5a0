// The steady-state stop (averaging.steady_tolerance, homogenization/steady_state.hpp): the
// coarse default pair with both phases, dragged for 5 T₀ and averaged over [3, 5] T₀, against
// the same scene stopped once the averages of one slip period differ from the period before by
// less than 1e-6. Once the response repeats with the slip period L/v̄_T, the last period's
// averages are those of any whole number of periods: the two runs must agree to 1e-6 (README,
// Verification), although their windows differ and the stopped run skips the end of the line.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "run_sliding_scene.hpp"

namespace {

using slipscale::testing::run_sliding_yaml;

using slipscale::testing::coarse_default;
using slipscale::testing::Drag;

// The coarse default with both phases, 5 T₀ of dragging averaged over [3, 5] T₀.
std::string thermal_pair(double steady_tolerance) {
  return coarse_default(0.2, Drag{5.0, 3.0, 2.0, steady_tolerance}, "",
                        "outputs: {friction: true, partitioning: true, temperature_jump: true}\n");
}

TEST(SteadyStop, AgreesWithTheFixedWindowOfTheFullTimeLine) {
  const auto full = run_sliding_yaml(thermal_pair(0.0));
  const auto stopped = run_sliding_yaml(thermal_pair(1e-6));
  const double T0 = 1.0;  // L₀ = 10 µm at v̄_T = 10 m/s
  ASSERT_FALSE(full.time_line.steady);
  ASSERT_TRUE(stopped.time_line.steady) << "no steady state within 5 T0";
  std::printf("stopped after %.3f T0 of dragging (%d steps skipped), last change %.3e (%s)\n",
              stopped.time_line.dragged / T0, stopped.time_line.skipped_steps,
              stopped.time_line.change, stopped.time_line.change_output.c_str());
  // It skipped part of the line, and its window (the last period) is not the fixed one.
  EXPECT_LT(stopped.time_line.dragged, 5.0 * T0 - 0.5 * T0);
  EXPECT_NEAR(stopped.time_line.window_duration, 1.0 * T0, 1e-9);
  EXPECT_LT(stopped.steps.size(), full.steps.size());
  for (const char* k : {"k_m", "k_d", "gamma1", "gamma2", "theta_c_macro", "contact_fraction"}) {
    const double a = stopped.averages.at(k), b = full.averages.at(k);
    std::printf("%-16s full %.12g stopped %.12g rel %.2e\n", k, b, a, std::abs(a - b) / b);
    EXPECT_LT(std::abs(a - b), 1e-6 * std::abs(b)) << k;
  }
}

}  // namespace
