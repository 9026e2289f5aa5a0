// The rooms of the step loop: the step controller halves a failing substep and covers the
// nominal step exactly, and stops with the last reason after max_cutbacks; the time line ramps
// t̄_N and then drags at v̄_T; the predictor reproduces a motion polynomial in time of its order
// exactly (Lagrange extrapolation on equal steps) and never extrapolates across a phase change.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "io/scene.hpp"
#include "stepping/predictor.hpp"
#include "stepping/step_controller.hpp"
#include "stepping/time_line.hpp"

namespace {

using namespace slipscale;

TEST(StepController, HalvesUntilAttemptsSucceedAndCoversTheNominalStep) {
  // An attempt succeeds only when its substep is at most a quarter of the nominal step.
  stepping::StepController control(4);
  double done = 0.0;
  std::vector<double> accepted;
  int reported = 0;
  control.on_cutback([&](const std::string& why) {
    EXPECT_EQ(why, "too long");
    ++reported;
  });
  const auto out = control.advance(
      0, [&] { return done < 1.0 - 1e-14; },
      [&](const stepping::SubStep& s) -> std::string {
        if (s.fraction > 0.25) return "too long";
        const double h = std::min(s.fraction, 1.0 - done);
        done += h;
        accepted.push_back(h);
        return "";
      });
  EXPECT_TRUE(out.ok);
  EXPECT_EQ(out.cutbacks, 2);
  EXPECT_EQ(reported, 2);
  ASSERT_EQ(accepted.size(), 4u);  // the level stays for the rest of the nominal step
  for (double h : accepted) EXPECT_EQ(h, 0.25);
  EXPECT_EQ(done, 1.0);
}

TEST(StepController, StopsAfterTheAllowedCutbacksWithTheLastReason) {
  stepping::StepController control(3);
  int attempts = 0, last_level = -1;
  bool saw_last = false;
  const auto out = control.advance(
      2, [] { return true; },
      [&](const stepping::SubStep& s) -> std::string {
        ++attempts;
        last_level = s.level;
        saw_last = saw_last || s.last_level;
        return "attempt " + std::to_string(attempts);
      });
  EXPECT_FALSE(out.ok);
  EXPECT_EQ(attempts, 4);    // base level 2, then 3 cutbacks
  EXPECT_EQ(last_level, 5);  // 2 + 3: the smallest substep, 1/32 of the nominal one
  EXPECT_TRUE(saw_last);     // where the fallbacks may be tried
  EXPECT_EQ(out.cutbacks, 3);
  EXPECT_EQ(out.failure, "attempt 4");
}

TEST(TimeLine, RampThenDragging) {
  const auto scene = io::parse_scene(
      "loading: {pressure: 2.0, velocity: 5.0, ramp_time: 1.0, ramp_steps: 4, drag_time: 3.0, "
      "time_step: 0.5}\naveraging: {start: 1.0, duration: 2.0}",
      "t.yaml");
  const stepping::TimeLine line(scene);
  const double T0 = 10.0 / 5.0;  // L₀ / v̄_T
  EXPECT_DOUBLE_EQ(scene.T0, T0);
  EXPECT_EQ(line.ramp_steps(), 4);
  EXPECT_EQ(line.drag_steps(), 6);
  EXPECT_DOUBLE_EQ(line.time_of(4), T0);
  EXPECT_DOUBLE_EQ(line.time_of(10), 4.0 * T0);
  EXPECT_DOUBLE_EQ(line.pressure_at(0.5 * T0), 1.0);  // linear ramp of t̄_N
  EXPECT_DOUBLE_EQ(line.pressure_at(3.0 * T0), 2.0);
  EXPECT_FALSE(line.dragging_at(T0));
  EXPECT_TRUE(line.dragging_at(1.25 * T0));
  EXPECT_DOUBLE_EQ(line.slip_at(0.5 * T0), 0.0);
  EXPECT_DOUBLE_EQ(line.slip_at(2.0 * T0), 5.0 * T0);  // v̄_T (t − ramp)
  EXPECT_EQ(line.base_level(5), 2);                    // the drag onset in quarter steps
  EXPECT_EQ(line.base_level(6), 0);
}

TEST(Predictor, ExtrapolatesPolynomialMotionExactlyWithinAPhase) {
  auto comm = Tpetra::getDefaultComm();
  auto map = Teuchos::rcp(new Map(8, 0, comm));
  // u(t) = a + b t + c t² + d t³ per entry: the cubic predictor is exact after four equal steps.
  auto motion = [&](double t) {
    Vector u(map);
    auto h = u.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t l = 0; l < h.extent(0); ++l) {
      const double x = static_cast<double>(map->getGlobalElement(l));
      h(l, 0) = 1.0 + x + (0.5 - x) * t + 0.3 * x * t * t - 0.05 * t * t * t;
    }
    return u;
  };
  stepping::Predictor p;
  const double dt = 0.1;
  p.accept(motion(0.0), motion(0.0), 0.0, dt, true, true);  // the run's first step: no trend
  for (int k = 1; k <= 4; ++k)
    p.accept(motion((k - 1) * dt), motion(k * dt), k * dt, dt, true, false);
  Vector u(map), error(map);
  p.predict(motion(4 * dt), 4 * dt, dt, true, u);
  error.update(1.0, u, -1.0, motion(5 * dt), 0.0);
  EXPECT_LT(error.normInf(), 1e-12);
  // A change of phase (the ramp ends): no extrapolation from the other phase's trend.
  p.predict(motion(4 * dt), 4 * dt, dt, false, u);
  error.update(1.0, u, -1.0, motion(4 * dt), 0.0);
  EXPECT_EQ(error.normInf(), 0.0);
}

// Steady sliding repeats with the slip period P: u(t) = a + b t + periodic part. Once the
// predictor holds a period of accepted dragging states, the state one period back predicts
// the next step exactly (u_n + u(t_{n+1} − P) − u(t_n − P)), where the cubic extrapolation
// is off by O((2π Δt/P)⁴); without a period (set_period(0)) it stays the extrapolation.
TEST(Predictor, OnePeriodBackPredictsARepeatingMotionExactly) {
  auto comm = Tpetra::getDefaultComm();
  auto map = Teuchos::rcp(new Map(8, 0, comm));
  const double P = 1.0, dt = 0.05, pi = std::acos(-1.0);
  auto motion = [&](double t) {
    Vector u(map);
    auto h = u.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t l = 0; l < h.extent(0); ++l) {
      const double x = static_cast<double>(map->getGlobalElement(l));
      h(l, 0) = x + 0.7 * t + 0.2 * std::sin(2 * pi * (t / P + 0.1 * x)) +
                0.05 * std::cos(6 * pi * t / P);
    }
    return u;
  };
  for (double period : {P, 0.0}) {
    stepping::Predictor p;
    p.set_period(period);
    p.accept(motion(0.0), motion(0.0), 0.0, dt, true, true);
    const int n = 30;  // 1.5 periods
    for (int k = 1; k <= n; ++k)
      p.accept(motion((k - 1) * dt), motion(k * dt), k * dt, dt, true, false);
    Vector u(map), error(map);
    p.predict(motion(n * dt), n * dt, dt, true, u);
    error.update(1.0, u, -1.0, motion((n + 1) * dt), 0.0);
    if (period > 0.0)
      EXPECT_LT(error.normInf(), 1e-12);
    else
      EXPECT_GT(error.normInf(), 1e-5);  // the cubic extrapolation's error
  }
}

}  // namespace
