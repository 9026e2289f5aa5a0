#pragma once
/// \file sliding_test.hpp
/// \brief The sliding test's objects and step loop (internal to problems/: sliding.cpp runs
/// the loop, sliding_checkpoint.cpp saves and restores its state).

#include <chrono>
#include <memory>
#include <stdexcept>
#include <vector>

#include "assembly/face_loads.hpp"
#include "assembly/mechanics_problem.hpp"
#include "contact/enforcement.hpp"
#include "contact/mortar_contact.hpp"
#include "geometry/sample.hpp"
#include "homogenization/steady_state.hpp"
#include "problems/sliding.hpp"
#include "solvers/linear_solver.hpp"
#include "stepping/predictor.hpp"
#include "stepping/step_controller.hpp"
#include "stepping/time_line.hpp"
#include "thermal/thermal_phase.hpp"

namespace slipscale::problems::detail {

using geometry::Face;
using homogenization::StepPoint;

/// 1 at the owned dofs of component comp of body b, 0 elsewhere.
inline Teuchos::RCP<Vector> body_mask(const assembly::Discretization& d,
                                      Teuchos::RCP<const Map> map, int body, int comp) {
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
    prob.set_nonsmooth_hooks({[this](bool on) { contact.set_edge_tangent(on); },
                              [this]() { contact.begin_line_search(); },
                              [this]() { return contact.reversal_fraction(); },
                              [this, reject = scene.newton.reject_contact_free]() {
                                return !reject || contact.contact_length() > 0.0;
                              }});
    prob.set_extra_terms([this](const Vector& u, Vector& R, bool with_matrix) {
      contact.add(u, sys, R, with_matrix);
    });
    configure(linear);
  }

  /// A linear solver set up for this model: MueLu's near-nullspace (rigid-body modes) and
  /// coordinates, the banded LU's candidate ordering (the bodies stacked). perf/bench_linear
  /// sets its solvers up the same way.
  void configure(solvers::LinearSolver& s) const {
    s.set_near_nullspace(prob.rigid_body_modes(), prob.node_coordinates(), 2);
    s.set_band_ordering(disc.stacked_dof_order());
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
  solvers::NewtonMemory newton_memory;  // the last solve's Newton rate, for the next
  /// The ramp's trend of the normal multipliers: their values at the start of the last accepted
  /// ramp step and that step's length (none in the first step and while dragging).
  struct MultiplierTrend {
    std::vector<double> before;
    double dt = 0.0;
  } multiplier_trend;
  explicit LoopState(Teuchos::RCP<const Map> map) : u(map), u_committed(map), f(map), R(map) {}
};

class SlidingTest {
 public:
  SlidingTest(const io::Scene& scene, Teuchos::RCP<const Comm> comm, io::SlidingObserver* obs,
              const RunControl& control)
      : scene_(scene),
        control_(control),
        model_(scene, comm),
        line_(scene),
        state_(model_.sys.owned_map()),
        steady_(steady_stop(scene)),
        obs_(obs ? obs : &quiet_) {
    // Newton's relative tolerance refers to the full load (ramp steps with small loads are
    // not held to a tighter absolute standard than the rest).
    full_load_ = scene.loading.pressure * model_.unit->norm2();
  }
  SlidingResult run();

 private:
  static homogenization::SteadyStop steady_stop(const io::Scene& scene);
  bool steady_reached(int k);
  void time_line_outcome(SlidingResult& out) const;
  homogenization::AveragingSetup averaging_setup(double start, double duration) const;
  bool advance(const stepping::StepController& control, int k);
  SlidingResult interrupted(int k, double wall_seconds);
  StepPoint point_at(double t_to, double dt) const;
  std::string attempt(const stepping::SubStep& sub, double t_target, double dt_nominal);
  std::string attempt_from(const stepping::SubStep& sub, double t_target, double dt_nominal,
                           bool balance, bool& unbalanced);
  bool predict(const StepPoint& p, bool balance);
  double limit_ramp_force(double limit);
  void predict_multipliers(const StepPoint& p);
  void accept(const StepPoint& p, const contact::EnforcementResult& e, const Vector& u_pred,
              int cutbacks);
  void thermal_phase(const StepPoint& p, homogenization::SlidingStep& st);
  std::string where(int k, double t) const;
  io::RunHeader header() const;
  void finish(SlidingResult& out) const;
  // sliding_checkpoint.cpp
  void restore(const io::CheckpointData& c);
  void checkpoint(int next_step, double wall_seconds);
  /// Collective: 0 go on, 1 write a checkpoint, 2 write one and stop (a signal).
  int checkpoint_due(int k, double wall_seconds);

  const io::Scene& scene_;
  RunControl control_;
  SlidingModel model_;
  stepping::TimeLine line_;
  LoopState state_;
  homogenization::SteadyStop steady_;
  io::SlidingObserver quiet_;
  io::SlidingObserver* obs_;
  double full_load_ = 0.0;
  SlidingResult out_;
  int last_checkpoint_step_ = 0;
  double last_checkpoint_wall_ = 0.0;
};

}  // namespace slipscale::problems::detail
