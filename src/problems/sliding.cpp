#include "problems/sliding.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "assembly/face_loads.hpp"
#include "assembly/mechanics_problem.hpp"
#include "contact/enforcement.hpp"
#include "contact/mortar_contact.hpp"
#include "geometry/sample.hpp"
#include "homogenization/averages.hpp"
#include "homogenization/measures.hpp"
#include "solvers/linear_solver.hpp"
#include "stepping/predictor.hpp"
#include "stepping/step_controller.hpp"
#include "stepping/time_line.hpp"
#include "thermal/thermal_phase.hpp"
#include "util/timers.hpp"

namespace slipscale::problems {

namespace {

using geometry::Face;
using homogenization::StepPoint;

/// 1 at the owned dofs of component comp of body b, 0 elsewhere.
Teuchos::RCP<Vector> body_mask(const assembly::Discretization& d, Teuchos::RCP<const Map> map,
                               int body, int comp) {
  auto v = Teuchos::rcp(new Vector(map));
  auto h = v->getLocalViewHost(Tpetra::Access::OverwriteAll);
  const auto& owned = d.owned_dofs();
  for (size_t l = 0; l < owned.size(); ++l) {
    int b, cp;
    d.node_location(static_cast<int>(owned[l] / 2), b, cp);
    h(l, 0) = (b == body && owned[l] % 2 == comp) ? 1.0 : 0.0;
  }
  return v;
}

/// The sliding test's objects (DESIGN.md §2, data flow): samples, numbering and partition, the
/// Tpetra system with the contact faces coupled all-to-all, the mechanics with mortar contact,
/// the thermal phase when ϑ̄_c is requested (§1.9), the linear solver.
struct SlidingModel {
  geometry::Sample sample;
  assembly::Discretization disc;
  assembly::FESystem sys;
  assembly::MechanicsProblem prob;
  contact::MortarContact contact;
  Teuchos::RCP<Vector> unit;     // dead load of a unit pressure on the slave's outer face
  Teuchos::RCP<Vector> slave_y;  // the slave's vertical dofs (its rigid approach)
  std::unique_ptr<thermal::ThermalPhase> thermal;
  solvers::LinearSolver linear;
  double L;

  SlidingModel(const io::Scene& scene, Teuchos::RCP<const Comm> comm)
      : sample(geometry::build_sample(scene.sample)),
        disc({&sample.bodies[0], &sample.bodies[1]}, comm->getSize(), comm->getRank()),
        sys(disc, comm, 0, {contact::MortarContact::face_dofs(disc)}),
        prob(sys, scene.materials),
        contact(disc, sys.owned_map(), scene.contact),
        unit(assembly::face_traction(sys, geometry::slave, Face::top, 0.0, -1.0)),
        slave_y(body_mask(disc, sys.owned_map(), geometry::slave, 1)),
        thermal(thermal_phase(scene, sys)),
        linear(scene.linear_solver),
        L(scene.sample.length) {
    prob.set_extra_terms([this](const Vector& u, Vector& R, bool with_matrix) {
      contact.add(u, sys, R, with_matrix);
    });
    linear.set_near_nullspace(prob.rigid_body_modes(), prob.node_coordinates(), 2);
  }

  /// The thermal phase (DESIGN.md §1.6 step 2, §1.9): only when ϑ̄_c is requested.
  static std::unique_ptr<thermal::ThermalPhase> thermal_phase(const io::Scene& scene,
                                                              assembly::FESystem& sys) {
    if (!scene.outputs.temperature_jump) return nullptr;
    return std::make_unique<thermal::ThermalPhase>(
        sys, scene.thermal, std::vector<double>{scene.materials[0].theta, scene.materials[1].theta},
        scene.materials[0].law.theta0);
  }

  /// Boundary conditions and load of a step (DESIGN.md §1.3): the master's outer face clamped,
  /// the slave's outer face moved by the slip, the dead load −t̄_N on it.
  void load_step(const StepPoint& p, Vector& f) {
    prob.clear_dirichlet();
    auto zero = [](double, double) { return 0.0; };
    prob.prescribe_face(geometry::master, Face::bottom, 0, zero);
    prob.prescribe_face(geometry::master, Face::bottom, 1, zero);
    const double ux = p.slip;
    prob.prescribe_face(geometry::slave, Face::top, 0, [ux](double, double) { return ux; });
    f.update(p.pressure, *unit, 0.0);
    prob.set_external_force(f);
    prob.set_time_step(p.dt);
  }
};

/// A failure that no cutback can help (the thermal phase's linear solve): the run stops.
struct RunStop : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The step loop's state between steps.
struct LoopState {
  Vector u, u_committed, f, R;
  stepping::Predictor predictor;
  double t_done = 0.0;
  double t_attempt = 0.0;  // end of the last attempted substep
  int steps = 0;
  bool first = true;
  bool previous_stabilized = false;
  explicit LoopState(Teuchos::RCP<const Map> map) : u(map), u_committed(map), f(map), R(map) {}
};

class SlidingTest {
 public:
  SlidingTest(const io::Scene& scene, Teuchos::RCP<const Comm> comm, io::SlidingObserver* obs)
      : scene_(scene),
        model_(scene, comm),
        line_(scene),
        state_(model_.sys.owned_map()),
        obs_(obs ? obs : &quiet_) {
    // Newton's relative tolerance refers to the full load (ramp steps with small loads are
    // not held to a tighter absolute standard than the rest).
    full_load_ = scene.loading.pressure * model_.unit->norm2();
  }
  SlidingResult run();

 private:
  StepPoint point_at(double t_to, double dt) const;
  std::string attempt(const stepping::SubStep& sub, double t_target, double dt_nominal);
  void predict(const StepPoint& p);
  void accept(const StepPoint& p, const contact::EnforcementResult& e, const Vector& u_pred,
              int cutbacks);
  void thermal_phase(const StepPoint& p, homogenization::SlidingStep& st);
  std::string where(int k, double t) const;
  io::RunHeader header() const;
  void finish(SlidingResult& out) const;

  const io::Scene& scene_;
  SlidingModel model_;
  stepping::TimeLine line_;
  LoopState state_;
  io::SlidingObserver quiet_;
  io::SlidingObserver* obs_;
  double full_load_ = 0.0;
  SlidingResult out_;
};

/// The time line and the step loop: every nominal step advanced by the step controller, each
/// attempt one predictor + contact enforcement, each accepted step measured, averaged at the end.
SlidingResult SlidingTest::run() {
  const auto wall0 = std::chrono::steady_clock::now();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  out_.num_dofs = model_.disc.num_dofs();
  obs_->started(header());
  stepping::StepController control(scene_.fallbacks.max_cutbacks);
  int k = 0;
  control.on_cutback([&](const std::string& why) {
    obs_->note("step " + std::to_string(k) + ": " + why + "; halving the step");
  });
  for (k = 1; k <= line_.num_steps(); ++k) {
    const double t_target = line_.time_of(k), dt_nominal = t_target - line_.time_of(k - 1);
    auto unfinished = [&] { return state_.t_done < t_target - line_.tolerance(); };
    auto attempt = [&](const stepping::SubStep& s) {
      return this->attempt(s, t_target, dt_nominal);
    };
    stepping::StepOutcome outcome;
    try {
      outcome = control.advance(line_.base_level(k), unfinished, attempt);
    } catch (const RunStop& e) {
      outcome = {false, 0, ""};
      out_.message = where(k, state_.t_attempt) + ": " + e.what();
    }
    if (!outcome.ok) {
      if (out_.message.empty())
        out_.message = where(k, state_.t_attempt) + ": no convergence after " +
                       std::to_string(control.max_cutbacks()) +
                       " step cutbacks: " + outcome.failure;
      out_.wall_seconds = wall();
      obs_->note("slipscale: " + out_.message);
      return out_;
    }
  }
  out_.converged = true;
  finish(out_);
  out_.wall_seconds = wall();
  obs_->finished(out_);
  return out_;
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

/// One attempt at the substep: loading, predictor, contact enforcement; "" when accepted.
std::string SlidingTest::attempt(const stepping::SubStep& sub, double t_target, double dt_nominal) {
  const double dt = std::min(dt_nominal * sub.fraction, t_target - state_.t_done);
  const StepPoint p = point_at(state_.t_done + dt, dt);
  state_.t_attempt = p.t;
  model_.load_step(p, state_.f);
  model_.contact.begin_step(state_.u_committed);
  const auto saved = model_.contact.multipliers();
  predict(p);
  model_.prob.apply_dirichlet(state_.u);
  const Vector u_pred(state_.u, Teuchos::Copy);
  contact::EnforcementSettings settings{scene_.newton, scene_.fallbacks, sub.last_level,
                                        state_.previous_stabilized, full_load_};
  const contact::EnforcementResult e = contact::enforce_contact(
      model_.contact, model_.prob, model_.linear, state_.u, u_pred, settings);
  if (!e.converged()) {
    model_.contact.set_multipliers(saved);
    return e.failure;
  }
  accept(p, e, u_pred, sub.failures_before);
  return "";
}

/// The predictor (stepping/predictor.hpp); at the very first step the slave is then lowered
/// rigidly until contact carries the load (the slave is held by contact alone).
void SlidingTest::predict(const StepPoint& p) {
  state_.predictor.predict(state_.u_committed, p.dt, p.dragging, state_.u);
  if (state_.first)
    state_.u.update(-model_.contact.rigid_approach(state_.u, p.pressure * model_.L),
                    *model_.slave_y, 1.0);
}

/// An accepted step: reactions, dissipation and heating, the contact committed, the thermal
/// phase, the state committed. The contact is not evaluated again: its pressures, tractions,
/// states and slips stay those of the converged solve, in equilibrium with the load
/// (re-evaluating after the multiplier update would give p + (p − λₙ), off by up to ε_N ×
/// tolerance), and they are what the frictional power, the traction history and the thermal
/// phase use.
void SlidingTest::accept(const StepPoint& p, const contact::EnforcementResult& e,
                         const Vector& u_pred, int cutbacks) {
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
  thermal_phase(p, st);
  model_.prob.commit(state_.u);
  state_.predictor.accept(state_.u_committed, p.dt, p.dragging, state_.first);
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
  const homogenization::AveragingSetup setup{scene_.loading.pressure, scene_.loading.velocity,
                                             scene_.T0, scene_.averaging.start * scene_.T0,
                                             scene_.averaging.duration * scene_.T0};
  homogenization::average(setup, out);
  using util::Phase;
  std::vector<Phase> phases = {Phase::element_assembly, Phase::contact, Phase::linear_setup,
                               Phase::linear_solve};
  if (model_.thermal)
    phases.insert(phases.end(),
                  {Phase::thermal_assembly, Phase::thermal_contact, Phase::thermal_solve});
  out.timings = util::phase_timings(phases);
}

}  // namespace

SlidingResult run_sliding(const io::Scene& scene, Teuchos::RCP<const Comm> comm,
                          io::SlidingObserver* observer) {
  SlidingTest test(scene, comm, observer);
  return test.run();
}

}  // namespace slipscale::problems
