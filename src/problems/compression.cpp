#include "problems/compression.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <chrono>
#include <cmath>
#include <ostream>

#include "assembly/face_loads.hpp"
#include "assembly/mechanics_problem.hpp"
#include "geometry/sample.hpp"
#include "solvers/linear_solver.hpp"
#include "solvers/newton.hpp"
#include "stepping/step_controller.hpp"

namespace slipscale::problems {

using geometry::Face;

double uniaxial_strain_step(const assembly::BodyMaterial& m, double p, double dt,
                            material::ThermoViscoelastic::State& state, double lam_old) {
  using State = material::ThermoViscoelastic::State;
  State next;
  material::ThermoViscoelastic::Response r;
  const double c_old[3] = {1.0, lam_old * lam_old, 0.0};
  double lam = lam_old;
  for (int it = 0; it < 30; ++it) {
    const double c[3] = {1.0, lam * lam, 0.0};
    m.law.update(c, c_old, m.theta, dt, state, next, r);
    // P₂₂ = λ S₂₂; dP₂₂/dλ = S₂₂ + λ² 𝔻₂₂ (δE₂₂ = λ δλ).
    const double step = (lam * r.S[1] + p) / (r.S[1] + lam * lam * r.D[1][1]);
    lam -= step;
    if (std::abs(step) < 1e-14 * lam) break;  // the update's round-off floor
  }
  const double c[3] = {1.0, lam * lam, 0.0};
  m.law.update(c, c_old, m.theta, dt, state, next, r);
  state = next;
  return lam;
}

std::vector<double> uniaxial_strain_history(const assembly::BodyMaterial& m,
                                            const std::vector<double>& pressures, double dt) {
  material::ThermoViscoelastic::State state;
  std::vector<double> out;
  double lam = 1.0;
  for (double p : pressures) {
    lam = uniaxial_strain_step(m, p, dt, state, lam);
    out.push_back(lam);
  }
  return out;
}

namespace {

/// Mean over the face of body b of the displacement component comp: for a periodic uniform
/// basis ∫N_i dx = h, so the mean is the average of the face's control values.
double face_mean(const assembly::Discretization& d, const Vector& u, int b, Face face, int comp,
                 const Comm& comm) {
  return assembly::face_sum(d, comm, u, b, face, comp) / d.body(b).num_cp_x();
}

/// λ of the exact homogeneous master after the committed (sub)steps: one material point
/// advanced with the same pressures and steps.
double homogeneous_stretch(const assembly::BodyMaterial& master, const std::vector<double>& p,
                           const std::vector<double>& dt) {
  material::ThermoViscoelastic::State point;
  double lam = 1.0;
  for (size_t k = 0; k < p.size(); ++k) lam = uniaxial_strain_step(master, p[k], dt[k], point, lam);
  return lam;
}

}  // namespace

namespace {

/// The compression problem's objects: each body compressed alone (no contact).
struct CompressionModel {
  geometry::Sample sample;
  assembly::Discretization disc;
  assembly::FESystem sys;
  assembly::MechanicsProblem prob;
  solvers::LinearSolver linear;
  Vector unit;  // nodal forces of a unit pressure on the slave's outer face and the master

  CompressionModel(const io::Scene& scene, Teuchos::RCP<const Comm> comm)
      : sample(geometry::build_sample(scene.sample)),
        disc({&sample.bodies[0], &sample.bodies[1]}, comm->getSize(), comm->getRank()),
        sys(disc, comm),
        prob(sys, scene.materials),
        linear(scene.linear_solver),
        unit(sys.owned_map()) {
    // Slave bonded at its rough face, outer face u_x = 0; master clamped at its outer face.
    // Dead-load pressure on the slave's outer face and the master's surface.
    auto zero = [](double, double) { return 0.0; };
    prob.prescribe_face(0, Face::bottom, 0, zero);
    prob.prescribe_face(0, Face::bottom, 1, zero);
    prob.prescribe_face(0, Face::top, 0, zero);
    prob.prescribe_face(1, Face::bottom, 0, zero);
    prob.prescribe_face(1, Face::bottom, 1, zero);
    auto unit_slave = assembly::face_traction(sys, 0, Face::top, 0.0, -1.0);
    auto unit_master = assembly::face_traction(sys, 1, Face::top, 0.0, -1.0);
    unit.update(1.0, *unit_slave, 1.0, *unit_master, 0.0);
    linear.set_near_nullspace(prob.rigid_body_modes(), prob.node_coordinates(), 2);
  }
};

/// The final displacement in natural dof order on every rank.
std::vector<double> gather_natural(const assembly::Discretization& disc, const Vector& u,
                                   const Comm& comm) {
  std::vector<double> local(disc.num_dofs(), 0.0), out(disc.num_dofs(), 0.0);
  auto uh = u.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t l = 0; l < uh.extent(0); ++l) {
    const GO g = u.getMap()->getGlobalElement(l);
    local[2 * disc.natural(static_cast<int>(g / 2)) + g % 2] = uh(l, 0);
  }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(local.size()), local.data(),
                     out.data());
  return out;
}

}  // namespace

CompressionResult run_compression(const io::Scene& scene, Teuchos::RCP<const Comm> comm,
                                  bool gather_displacement,
                                  const std::function<void(const CompressionStep&)>& on_step) {
  const auto t0 = std::chrono::steady_clock::now();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  CompressionModel m(scene, comm);
  CompressionResult out;
  out.num_dofs = m.disc.num_dofs();
  // The ramp over ramp_time: one time step per load step, halved on Newton failure; the exact
  // homogeneous master follows the same committed (sub)steps.
  const double ramp_time = scene.loading.ramp_time * scene.T0, pressure = scene.loading.pressure;
  const int n = scene.loading.ramp_steps;
  const double dt = ramp_time / n;
  Vector u(m.sys.owned_map()), u_committed(m.sys.owned_map()), f(m.sys.owned_map());
  double p_done = 0.0;
  std::vector<double> pressures_done, dts_done;
  const stepping::StepController control(scene.fallbacks.max_cutbacks);
  for (int s = 1; s <= n; ++s) {
    CompressionStep st;
    const double p_target = pressure * s / n, dp = p_target - p_done;
    auto unfinished = [&] { return p_done < p_target - 1e-14 * std::max(1.0, p_target); };
    auto attempt = [&](const stepping::SubStep& sub) -> std::string {
      const double p_to = std::min(p_target, p_done + dp * sub.fraction);
      m.prob.set_time_step(dt * sub.fraction);
      f.update(p_to, m.unit, 0.0);
      m.prob.set_external_force(f);
      m.prob.apply_dirichlet(u);
      const solvers::NewtonResult nr =
          solvers::newton_solve(m.prob, m.linear, u, scene.newton, f.norm2());
      st.newton_iterations += nr.iterations;
      st.linear_iterations += nr.linear_iterations;
      st.residual_norms = nr.residual_norms;
      if (!nr.converged) {
        u.assign(u_committed);  // the committed material state was never touched
        return nr.message;
      }
      m.prob.commit(u);
      u_committed.assign(u);
      p_done = p_to;
      pressures_done.push_back(p_to);
      dts_done.push_back(dt * sub.fraction);
      return "";
    };
    const stepping::StepOutcome outcome = control.advance(0, unfinished, attempt);
    st.cutbacks = outcome.cutbacks;
    st.pressure = p_done;
    st.slave_mean_uy = face_mean(m.disc, u, 0, Face::top, 1, *comm);
    st.master_mean_uy = face_mean(m.disc, u, 1, Face::top, 1, *comm);
    st.master_uy_homogeneous =
        (homogeneous_stretch(scene.materials[1], pressures_done, dts_done) - 1.0) *
        scene.sample.height;
    st.integrals = m.sys.integrals();
    if (!outcome.ok) {
      out.message = "step " + std::to_string(s) + ": Newton failed after " +
                    std::to_string(control.max_cutbacks()) + " step cutbacks: " + outcome.failure;
      out.wall_seconds = wall();
      return out;
    }
    out.steps.push_back(st);
    if (on_step) on_step(st);
  }
  out.master_uy_uniaxial = out.steps.back().master_uy_homogeneous;
  out.converged = true;
  if (gather_displacement) out.displacement = gather_natural(m.disc, u, *comm);
  out.wall_seconds = wall();
  return out;
}

}  // namespace slipscale::problems
