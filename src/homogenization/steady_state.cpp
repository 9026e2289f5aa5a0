#include "homogenization/steady_state.hpp"

#include <cmath>

namespace slipscale::homogenization {

SteadyStop::SteadyStop(double tolerance, double period, double drag_step,
                       std::vector<std::string> outputs, std::string not_periodic)
    : tolerance_(tolerance),
      period_(period),
      steps_per_period_(drag_step > 0 ? static_cast<int>(std::lround(period / drag_step)) : 0),
      outputs_(std::move(outputs)),
      not_periodic_(std::move(not_periodic)) {}

bool SteadyStop::due(int drag_steps_done) const {
  return steps_per_period_ > 0 && drag_steps_done >= 2 * steps_per_period_;
}

double SteadyStop::last_due(double t_drag) const {
  return t_drag >= (2.0 - 1e-9) * period_ ? t_drag : 0.0;
}

PeriodChange SteadyStop::change(const std::vector<SlidingStep>& steps, const AveragingSetup& setup,
                                double t_drag) const {
  const auto now = window_averages(steps, setup, t_drag - period_, t_drag);
  const auto before = window_averages(steps, setup, t_drag - 2 * period_, t_drag - period_);
  PeriodChange c;
  for (const std::string& k : outputs_) {
    const auto a = now.find(k), b = before.find(k);
    if (a == now.end() || b == before.end()) continue;
    const double scale = std::abs(a->second);
    const double d = std::abs(a->second - b->second) / (scale > 0 ? scale : 1.0);
    if (!(d <= c.change)) {  // NaN counts as the largest change
      c.change = d;
      c.output = k;
    }
  }
  return c;
}

std::vector<std::string> steady_outputs(bool partitioning, bool temperature_jump) {
  std::vector<std::string> out = {"k_m", "k_d"};
  if (partitioning) out.insert(out.end(), {"gamma1", "gamma2"});
  if (temperature_jump) out.push_back("theta_c_macro");
  return out;
}

}  // namespace slipscale::homogenization
