#include "stepping/time_line.hpp"

#include <algorithm>
#include <cmath>

namespace slipscale::stepping {

TimeLine::TimeLine(const io::Scene& scene)
    : T0_(scene.T0), pressure_(scene.loading.pressure), velocity_(scene.loading.velocity) {
  const io::LoadingOptions& l = scene.loading;
  const double drag_time = l.drag_time * T0_, time_step = l.time_step * T0_;
  ramp_time_ = l.ramp_time * T0_;
  n_ramp_ = l.ramp_steps;
  n_drag_ = drag_time > 0 ? std::max(1, static_cast<int>(std::lround(drag_time / time_step))) : 0;
  dt_ramp_ = ramp_time_ / n_ramp_;
  dt_drag_ = n_drag_ ? drag_time / n_drag_ : 0.0;
}

}  // namespace slipscale::stepping
