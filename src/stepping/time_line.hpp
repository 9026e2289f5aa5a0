#pragma once
/// \file time_line.hpp
/// \brief The time line of the sliding test (DESIGN.md §1.3): t̄_N ramped over ramp_time in
/// ramp_steps steps without slip, then dragging at v̄_T for drag_time in steps of time_step
/// (times in µs here; the scene gives them in T₀). The nominal steps k = 1 … num_steps().

#include "io/scene.hpp"

namespace slipscale::stepping {

class TimeLine {
 public:
  explicit TimeLine(const io::Scene& scene);

  int ramp_steps() const { return n_ramp_; }
  int drag_steps() const { return n_drag_; }
  int num_steps() const { return n_ramp_ + n_drag_; }
  double T0() const { return T0_; }
  double ramp_time() const { return ramp_time_; }
  double drag_step() const { return dt_drag_; }
  /// \brief End of nominal step k (k = 0: the start).
  double time_of(int k) const {
    return k <= n_ramp_ ? k * dt_ramp_ : ramp_time_ + (k - n_ramp_) * dt_drag_;
  }
  /// \brief Substeps of nominal step k start at level 2 (quarter steps) at the onset of
  /// dragging (stick → slip over the whole contact), else at 0.
  int base_level(int k) const { return k == n_ramp_ + 1 ? 2 : 0; }
  /// \brief Times closer than this are the same (step ends, the ramp's end).
  double tolerance() const { return 1e-12 * T0_; }

  double pressure_at(double t) const {
    return t >= ramp_time_ ? pressure_ : pressure_ * t / ramp_time_;
  }
  bool dragging_at(double t) const { return t > ramp_time_ + tolerance(); }
  double drag_time_at(double t) const { return t > ramp_time_ ? t - ramp_time_ : 0.0; }
  /// \brief The imposed slip v̄_T (t − ramp_time) of the slave's outer face (0 in the ramp).
  double slip_at(double t) const { return velocity_ * drag_time_at(t); }

 private:
  double T0_, pressure_, velocity_, ramp_time_, dt_ramp_, dt_drag_;
  int n_ramp_, n_drag_;
};

}  // namespace slipscale::stepping
