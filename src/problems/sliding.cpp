#include "problems/sliding.hpp"

#include <chrono>
#include <cmath>
#include <memory>

#include "homogenization/averages.hpp"
#include "homogenization/measures.hpp"
#include "problems/field_frames.hpp"
#include "problems/sliding_test.hpp"
#include "stepping/step_controller.hpp"
#include "util/stop_signal.hpp"
#include "util/timers.hpp"

namespace slipscale::problems {

namespace detail {

/// The time line and the step loop: every nominal step advanced by the step controller, each
/// attempt one predictor + contact enforcement, each accepted step measured, averaged at the end.
SlidingResult SlidingTest::run() {
  const auto wall0 = std::chrono::steady_clock::now();
  const double wall_before = control_.restart ? control_.restart->wall_seconds : 0.0;
  auto wall = [&] {
    return wall_before +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  out_.num_dofs = model_.disc.num_dofs();
  state_.predictor.set_period(scene_.newton.periodic_predictor ? steady_.period() : 0.0);
  obs_->started(header());
  int k = 1;
  if (control_.restart) {
    restore(*control_.restart);
    k = static_cast<int>(control_.restart->next_step);
    obs_->note("restarted from " + control_.checkpoint + " after step " + std::to_string(k - 1) +
               " (t/T0 = " + std::to_string(state_.t_done / scene_.T0) + ")");
  }
  stepping::StepController control(scene_.fallbacks.max_cutbacks);
  control.on_cutback([&](const std::string& why) {
    obs_->note("step " + std::to_string(k) + ": " + why + "; halving the step");
  });
  if (steady_.tolerance() > 0.0 && !steady_.not_periodic().empty())
    obs_->note("steady-state stop not applied: " + steady_.not_periodic() +
               "; the full time line is modeled");
  // A restart from the checkpoint written at a steady stop ends there again.
  bool steady = control_.restart && steady_reached(k - 1);
  for (; !steady && k <= line_.num_steps(); ++k) {
    if (!advance(control, k)) {
      out_.wall_seconds = wall();
      obs_->note("slipscale: " + out_.message);
      return out_;
    }
    steady = steady_reached(k);
    const int due = steady ? 0 : checkpoint_due(k, wall());
    if (due > 0) checkpoint(k + 1, wall());
    if (due == 2) return interrupted(k, wall());
  }
  if (!control_.checkpoint.empty()) checkpoint(k, wall());
  out_.converged = true;
  finish(out_);
  out_.wall_seconds = wall();
  obs_->finished(out_);
  return out_;
}

/// Stopped by a signal after nominal step k, its checkpoint written.
SlidingResult SlidingTest::interrupted(int k, double wall_seconds) {
  out_.interrupted = true;
  out_.message = where(k, state_.t_done) + ": stopped by " +
                 util::signal_name(util::stop_signal()) + " after writing " + control_.checkpoint +
                 "; continue with --restart";
  out_.wall_seconds = wall_seconds;
  obs_->note("slipscale: " + out_.message);
  return out_;
}

/// Nominal step k by the step controller; false (the reason in out_.message) when it fails.
bool SlidingTest::advance(const stepping::StepController& control, int k) {
  const double t_target = line_.time_of(k), dt_nominal = t_target - line_.time_of(k - 1);
  auto unfinished = [&] { return state_.t_done < t_target - line_.tolerance(); };
  auto attempt = [&](const stepping::SubStep& s) { return this->attempt(s, t_target, dt_nominal); };
  stepping::StepOutcome outcome;
  try {
    outcome = control.advance(line_.base_level(k), unfinished, attempt);
  } catch (const RunStop& e) {
    outcome = {false, 0, ""};
    out_.message = where(k, state_.t_attempt) + ": " + e.what();
  }
  if (outcome.ok) return true;
  if (out_.message.empty())
    out_.message = where(k, state_.t_attempt) + ": no convergence after " +
                   std::to_string(control.max_cutbacks()) + " step cutbacks: " + outcome.failure;
  return false;
}

std::string SlidingTest::where(int k, double t) const {
  return "step " + std::to_string(k) + " (t/T0 = " + std::to_string(t / scene_.T0) + ")";
}

StepPoint SlidingTest::point_at(double t_to, double dt) const {
  StepPoint p;
  p.t = t_to;
  p.dt = dt;
  p.dragging = line_.dragging_at(t_to);
  p.t_drag = line_.drag_time_at(t_to);
  p.pressure = line_.pressure_at(t_to);
  p.slip = line_.slip_at(t_to);
  return p;
}

/// One attempt at the substep: loading, predictor, contact enforcement; "" when accepted. An
/// attempt from a predicted state pressed in too deep (or, with retry_lifted, lifted) is tried
/// once more from the rigidly balanced one (see predict) before it counts as failed.
std::string SlidingTest::attempt(const stepping::SubStep& sub, double t_target, double dt_nominal) {
  bool unbalanced = false;
  const std::string failure = attempt_from(sub, t_target, dt_nominal, false, unbalanced);
  if (failure.empty() || !unbalanced) return failure;
  return attempt_from(sub, t_target, dt_nominal, true, unbalanced);
}

std::string SlidingTest::attempt_from(const stepping::SubStep& sub, double t_target,
                                      double dt_nominal, bool balance, bool& unbalanced) {
  auto timer = std::make_unique<util::ScopedTimer>(util::Phase::mechanical_phase);
  const double dt = std::min(dt_nominal * sub.fraction, t_target - state_.t_done);
  const StepPoint p = point_at(state_.t_done + dt, dt);
  state_.t_attempt = p.t;
  model_.load_step(p, state_.f);
  model_.contact.begin_step(state_.u_committed);
  const auto saved = model_.contact.multipliers();
  predict_multipliers(p);
  unbalanced = predict(p, balance);
  model_.prob.apply_dirichlet(state_.u);
  const Vector u_pred(state_.u, Teuchos::Copy);
  contact::EnforcementSettings settings{scene_.newton,  scene_.fallbacks,
                                        sub.last_level, state_.previous_stabilized,
                                        full_load_,     &state_.newton_memory};
  const contact::EnforcementResult e = contact::enforce_contact(
      model_.contact, model_.prob, model_.linear, state_.u, u_pred, settings);
  timer.reset();
  if (!e.converged()) {
    model_.contact.set_multipliers(saved);
    return e.failure;
  }
  state_.multiplier_trend = {p.dragging ? std::vector<double>() : saved.normal, p.dt};
  accept(p, e, u_pred, sub.failures_before);
  return "";
}

/// With contact.ramp_multiplier_trend, the ramp's multipliers extrapolated linearly in time
/// from the last accepted ramp step. The multipliers λ_N a step starts from are the last step's
/// pressures, so its first solve carries the whole load increment by penetration, and where
/// ε_N⁻¹ times that exceeds the tolerance a second augmentation follows: in every ramp step of
/// the default scene. From the extrapolated multipliers (exact where the pressures grow in
/// proportion to the load) the first solve mostly meets the tolerance: the default's ramp took
/// 154 Newton iterations instead of 188 (12 of its 20 steps with one augmentation instead of
/// two), its SUMMARY within 1e-11. Opt-in: the ramp's end state moves within the tolerance, and
/// an elastic pair's snap-throughs then land differently from period to period
/// (test_sliding_periodic's periods 1.6e-4 apart), the same as for the periodic predictor.
/// While dragging the contact zone travels over the slave's points: λ_N is the last step's.
void SlidingTest::predict_multipliers(const StepPoint& p) {
  const auto& trend = state_.multiplier_trend;
  if (!scene_.contact.ramp_multiplier_trend || p.dragging || trend.before.empty() ||
      !(trend.dt > 0.0))
    return;
  model_.contact.extrapolate_normal_multipliers(trend.before, p.dt / trend.dt);
}

/// The predictor (stepping/predictor.hpp). The slave is held by contact alone, so where the
/// predicted state touches nowhere (the very first step, or an extrapolation that lifted the
/// slave off a small spot by more than λ/ε_N: no active point, the tangent would be singular)
/// the slave is then shifted rigidly until contact carries the load; the same with `balance`.
/// Returns whether an attempt from the state left is retried from the balanced one if it fails:
/// where contact carries more than twice the load (pressed in too deep, e.g. by the ramp's
/// linear extrapolation while the contact zone grows) and, with solver.newton.retry_lifted,
/// less than half of it (the extrapolation lifted the slave: `unilateral-elastic`'s regular
/// pattern, in which such a full step failed at its first line search and its halves passed;
/// 350 halvings without, 13 with; off by default, see newton_options.hpp).
/// In the ramp, a predicted state carrying more than solver.newton.ramp_force_limit times the
/// load is first drawn back towards the last state (limit_ramp_force); whether a failed attempt
/// is retried from the balanced state still follows the extrapolation's own force. With
/// solver.newton.retry_from_last every failed attempt after the first step is retried, and a
/// retry starts from the last accepted state (balanced) instead of the extrapolation.
bool SlidingTest::predict(const StepPoint& p, bool balance) {
  state_.predictor.predict(state_.u_committed, state_.t_done, p.dt, p.dragging, state_.u);
  if (balance && scene_.newton.retry_from_last) state_.u.assign(state_.u_committed);
  const double load = p.pressure * model_.L;
  const double extrapolated = state_.first ? 0.0 : model_.contact.normal_force(state_.u);
  double force = extrapolated;
  const double limit = scene_.newton.ramp_force_limit * load;
  if (!p.dragging && !balance && limit > 0.0 && force > limit) force = limit_ramp_force(limit);
  if (!(force > 0.0) || balance) {
    state_.u.update(-model_.contact.rigid_approach(state_.u, load), *model_.slave_y, 1.0);
    return false;
  }
  return extrapolated > 2.0 * load || (scene_.newton.retry_lifted && force < 0.5 * load) ||
         (scene_.newton.retry_from_last && !state_.first);
}

/// The ramp's linear extrapolation u_pred = u_n + (u_n − u_{n−1}) shortened to u_n + r (u_pred −
/// u_n) with the largest r ∈ [0, 1] (bisection, to 2⁻²⁰) at which the contact force, with the
/// step's multipliers, is at most `limit`; returns that force. While the contact zone grows,
/// the extrapolation moves the points about to touch on into the master: in the default scene
/// at four ramp steps by 0.04 µm (λ − ε_N g̃/w⁰ = 40 MPa against 0.3 at the solution), a
/// predicted force of 17–72 against loads of 3–6.5, and those steps took 10–13 Newton
/// iterations each; with the limit 1.2 they take 5–6 (r = 0.01–0.86).
double SlidingTest::limit_ramp_force(double limit) {
  Vector increment(state_.u, Teuchos::Copy), v(state_.u.getMap());
  increment.update(-1.0, state_.u_committed, 1.0);
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 20; ++k) {
    const double mid = 0.5 * (lo + hi);
    v.update(1.0, state_.u_committed, mid, increment, 0.0);
    (model_.contact.normal_force(v) > limit ? hi : lo) = mid;
  }
  state_.u.update(1.0, state_.u_committed, lo, increment, 0.0);
  return model_.contact.normal_force(state_.u);
}

/// An accepted step: reactions, dissipation and heating, the contact committed, the thermal
/// phase, the state committed. The contact is not evaluated again: its pressures, tractions,
/// states and slips stay those of the converged solve, in equilibrium with the load
/// (re-evaluating after the multiplier update would give p + (p − λₙ), off by up to ε_N ×
/// tolerance), and they are what the frictional power, the traction history and the thermal
/// phase use.
void SlidingTest::accept(const StepPoint& p, const contact::EnforcementResult& e,
                         const Vector& u_pred, int cutbacks) {
  util::ScopedTimer timer(util::Phase::accepted_step);
  homogenization::SlidingStep st;
  st.point = p;
  st.solver = {e.newton_its,    e.linear_its,     e.augmentations, cutbacks,
               e.violation,     e.penalty_factor, e.stabilization, e.stabilization_stiffness,
               e.residual_norms};
  model_.prob.bulk_residual(state_.u, state_.R);
  model_.contact.commit(p.dt);
  st.measures = homogenization::measure_step(model_.sys, state_.R, model_.contact, p.pressure);
  if (e.stabilization > 0.0)
    homogenization::measure_stabilization(state_.u, u_pred, state_.u_committed,
                                          e.stabilization_stiffness, full_load_, p.dt, model_.L,
                                          st.measures);
  FieldFrames* fields = control_.fields && control_.fields->due(p.t) ? control_.fields : nullptr;
  if (fields) fields->collect(model_, state_.u, p);
  thermal_phase(p, st);
  if (fields) {
    homogenization::StepPoint at = p;
    at.step = state_.steps + 1;
    fields->write(model_, state_.u, at);
  }
  model_.prob.commit(state_.u);
  state_.predictor.accept(state_.u_committed, state_.u, p.t, p.dt, p.dragging, state_.first);
  state_.previous_stabilized = e.stabilization > 0.0;
  state_.u_committed.assign(state_.u);
  state_.t_done = p.t;
  state_.first = false;
  st.point.step = ++state_.steps;
  out_.steps.push_back(st);
  obs_->accepted(out_.steps.back());
}

/// The thermal phase on the frozen configuration, pressure and active set of the step; it
/// never feeds back (exact staggering, paper §4.2). Transient modes start at the onset of
/// dragging from the stationary field at full load (the ramp is the two-phase test's). Coupled
/// variant (DESIGN.md §1.7): the step's dissipation as heat sources, and the temperatures go
/// to the materials of the next step.
void SlidingTest::thermal_phase(const StepPoint& p, homogenization::SlidingStep& st) {
  if (!model_.thermal) return;
  thermal::ThermalPhase& th = *model_.thermal;
  const Vector& u = state_.u;
  const bool coupled = scene_.thermal.coupled && p.dragging;
  try {
    st.heat = coupled ? th.solve_coupled(u, model_.contact, p.dt, homogenization::gamma1_local)
              : scene_.thermal.transient && p.dragging ? th.solve_transient(u, model_.contact, p.dt)
                                                       : th.solve(u, model_.contact);
  } catch (const std::exception& e) {
    throw RunStop(e.what());
  }
  if (coupled)
    for (int b = 0; b < 2; ++b) model_.sys.set_point_temperatures(b, th.point_temperatures(b));
  st.thermal = true;
}

io::RunHeader SlidingTest::header() const {
  io::RunHeader h;
  h.dofs = out_.num_dofs;
  h.ramp_steps = line_.ramp_steps();
  h.drag_steps = line_.drag_steps();
  h.drag_step_over_T0 = line_.drag_step() / scene_.T0;
  h.T0 = scene_.T0;
  h.end_time = line_.time_of(line_.num_steps());
  h.enforcement = contact::enforcement_name(scene_.contact.enforcement);
  h.penalty = scene_.contact.penalty;
  h.friction = scene_.contact.friction;
  return h;
}

/// Averages, identities, running averages and the time per phase.
void SlidingTest::finish(SlidingResult& out) const {
  out.num_segments = model_.contact.num_segments();
  time_line_outcome(out);
  homogenization::average(
      averaging_setup(out.time_line.window_start, out.time_line.window_duration), out);
  using util::Phase;
  std::vector<Phase> phases = {Phase::element_assembly, Phase::residual_assembly, Phase::contact,
                               Phase::linear_setup, Phase::linear_solve};
  if (model_.thermal)
    phases.insert(phases.end(),
                  {Phase::thermal_assembly, Phase::thermal_contact, Phase::thermal_solve});
  if (control_.fields) phases.push_back(Phase::field_output);
  if (!control_.checkpoint.empty()) phases.push_back(Phase::checkpoint);
  phases.push_back(Phase::mechanical_phase);
  out.timings = util::phase_timings(phases);
  out.timing_calls = util::phase_calls(phases);
}

}  // namespace detail

SlidingResult run_sliding(const io::Scene& scene, Teuchos::RCP<const Comm> comm,
                          io::SlidingObserver* observer, const RunControl& control) {
  detail::SlidingTest test(scene, comm, observer, control);
  return test.run();
}

}  // namespace slipscale::problems
