/// \file sliding_time_line.cpp
/// \brief How much of its time line the sliding test models: the steady-state stop
/// (homogenization/steady_state.hpp) and the window the averages are then taken over.
#include <cmath>
#include <iomanip>
#include <sstream>

#include "problems/sliding_test.hpp"

namespace slipscale::problems::detail {

/// The steady stop of the scene (homogenization/steady_state.hpp): the slip period L/v̄_T; the
/// coupled variant never repeats (its temperatures feed back into the materials and drift).
homogenization::SteadyStop SlidingTest::steady_stop(const io::Scene& scene) {
  const stepping::TimeLine line(scene);
  const std::string not_periodic =
      scene.thermal.coupled ? "the coupled variant's temperatures feed back into the materials "
                              "and drift over the whole time line"
                            : "";
  return {
      scene.averaging.steady_tolerance, scene.sample.length / scene.loading.velocity,
      line.drag_step(),
      homogenization::steady_outputs(scene.outputs.partitioning, scene.outputs.temperature_jump),
      not_periodic};
}

/// After nominal step k: do the averages of the slip period ending there differ from the
/// period before by less than the tolerance? Then the run stops (and says so), unless k ends
/// the time line anyway.
bool SlidingTest::steady_reached(int k) {
  if (!steady_.active() || !steady_.due(k - line_.ramp_steps())) return false;
  const double t_drag = line_.drag_time_at(line_.time_of(k));
  const auto c = steady_.change(out_.steps, averaging_setup(0.0, 0.0), t_drag);
  out_.time_line.change = c.change;
  out_.time_line.change_output = c.output;
  // Steady at the end of the line: nothing to skip, the scene's window stays.
  if (!(c.change < steady_.tolerance()) || k == line_.num_steps()) return false;
  out_.time_line.steady = true;
  const double skipped = (line_.time_of(line_.num_steps()) - line_.time_of(k)) / scene_.T0;
  std::ostringstream note;
  note << std::setprecision(3) << "steady state after " << t_drag / scene_.T0
       << " T0 of dragging: the averages over the last slip period differ from the period "
          "before by at most "
       << c.change << " (" << c.output << ") < " << steady_.tolerance() << "; dragging stops, "
       << skipped << " T0 (" << line_.num_steps() - k
       << " steps) of the time line skipped, averages over the last period";
  obs_->note(note.str());
  return true;
}

homogenization::AveragingSetup SlidingTest::averaging_setup(double start, double duration) const {
  return {scene_.loading.pressure, scene_.loading.velocity, scene_.T0, start, duration};
}

/// What of the time line the run modeled, and the window the averages are taken over: the
/// last slip period at a steady stop, else the scene's window.
void SlidingTest::time_line_outcome(SlidingResult& out) const {
  homogenization::TimeLineOutcome& tl = out.time_line;
  tl.steady_tolerance = steady_.tolerance();
  tl.not_periodic = steady_.not_periodic();
  tl.period = steady_.period();
  tl.dragged = line_.drag_time_at(state_.t_done);
  const double end = line_.drag_time_at(line_.time_of(line_.num_steps()));
  tl.skipped = std::max(0.0, end - tl.dragged);
  tl.skipped_steps = static_cast<int>(std::lround(tl.skipped / line_.drag_step()));
  if (tl.steady) {
    tl.window_start = tl.dragged - tl.period;
    tl.window_duration = tl.period;
    return;
  }
  tl.window_start = scene_.averaging.start * scene_.T0;
  tl.window_duration = scene_.averaging.duration * scene_.T0;
  const double last = steady_.last_due(tl.dragged);
  if (steady_.active() && last > 0.0 && tl.change < 0.0) {  // a restart past the last check
    const auto c = steady_.change(out.steps, averaging_setup(0.0, 0.0), last);
    tl.change = c.change;
    tl.change_output = c.output;
  }
}

}  // namespace slipscale::problems::detail
