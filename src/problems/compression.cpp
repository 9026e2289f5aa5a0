#include "problems/compression.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_TimeMonitor.hpp>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <ostream>

#include "assembly/face_loads.hpp"
#include "assembly/mechanics_problem.hpp"
#include "geometry/sample.hpp"
#include "problems/scene_options.hpp"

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

}  // namespace

CompressionResult run_compression(const io::Scene& scene, Teuchos::RCP<const Comm> comm,
                                  std::ostream* log, bool gather_displacement,
                                  const std::function<void(const CompressionStep&)>& on_step) {
  const auto t0 = std::chrono::steady_clock::now();
  CompressionResult out;
  // 1. Samples, numbering, partition, Tpetra objects.
  const geometry::Sample sample = geometry::build_sample(scene.sample);
  assembly::Discretization disc({&sample.bodies[0], &sample.bodies[1]}, comm->getSize(),
                                comm->getRank());
  assembly::FESystem sys(disc, comm);
  out.num_dofs = disc.num_dofs();
  assembly::MechanicsProblem prob(sys, scene.materials);

  // 2. Boundary conditions: slave bonded at its rough face, outer face u_x = 0; master clamped
  //    at its outer face. Dead-load pressure on the slave's outer face and the master surface.
  auto zero = [](double, double) { return 0.0; };
  prob.prescribe_face(0, Face::bottom, 0, zero);
  prob.prescribe_face(0, Face::bottom, 1, zero);
  prob.prescribe_face(0, Face::top, 0, zero);
  prob.prescribe_face(1, Face::bottom, 0, zero);
  prob.prescribe_face(1, Face::bottom, 1, zero);
  auto unit_slave = assembly::face_traction(sys, 0, Face::top, 0.0, -1.0);
  auto unit_master = assembly::face_traction(sys, 1, Face::top, 0.0, -1.0);
  Vector unit(sys.owned_map());
  unit.update(1.0, *unit_slave, 1.0, *unit_master, 0.0);

  // 3. Solvers.
  solvers::LinearSolver linear(scene.linear_solver);
  linear.set_near_nullspace(prob.rigid_body_modes(), prob.node_coordinates(), 2);
  const solvers::NewtonOptions nopt = newton_options(scene);

  // 4. Ramp over scene.ramp_time: one time step per load step, halved on Newton failure.
  const double dt = scene.ramp_time / scene.ramp_steps;
  Vector u(sys.owned_map()), u_committed(sys.owned_map()), f(sys.owned_map());
  // The exact homogeneous master: one material point advanced with the same (sub)steps.
  assembly::BodyMaterial master = scene.materials[1];
  double p_done = 0.0, lam_done = 1.0;
  std::vector<double> pressures_done, dts_done;
  const bool root = comm->getRank() == 0;
  if (log && root) *log << "step  pressure    newton  linear  slave <u_y>top   master <u_y>top\n";
  for (int s = 1; s <= scene.ramp_steps; ++s) {
    CompressionStep st;
    const double p_target = scene.pressure * s / scene.ramp_steps;
    const double dp = p_target - p_done;
    int level = 0;
    std::string failure;
    while (p_done < p_target - 1e-14 * std::max(1.0, p_target)) {
      const double frac = std::ldexp(1.0, -level);
      const double p_to = std::min(p_target, p_done + dp * frac);
      prob.set_time_step(dt * frac);
      f.update(p_to, unit, 0.0);
      prob.set_external_force(f);
      prob.apply_dirichlet(u);
      const solvers::NewtonResult nr = solvers::newton_solve(prob, linear, u, nopt, f.norm2());
      st.newton_iterations += nr.iterations;
      st.linear_iterations += nr.linear_iterations;
      st.residual_norms = nr.residual_norms;
      if (nr.converged) {
        prob.commit(u);
        u_committed.assign(u);
        p_done = p_to;
        pressures_done.push_back(p_to);
        dts_done.push_back(dt * frac);
        continue;
      }
      u.assign(u_committed);  // the committed material state was never touched
      if (++level > scene.newton_max_cutbacks) {
        failure = nr.message;
        break;
      }
      ++st.cutbacks;
    }
    st.pressure = p_done;
    st.slave_mean_uy = face_mean(disc, u, 0, Face::top, 1, *comm);
    st.master_mean_uy = face_mean(disc, u, 1, Face::top, 1, *comm);
    {
      // Exact homogeneous master over the same committed (sub)steps.
      material::ThermoViscoelastic::State point;
      lam_done = 1.0;
      for (size_t k = 0; k < pressures_done.size(); ++k)
        lam_done = uniaxial_strain_step(master, pressures_done[k], dts_done[k], point, lam_done);
    }
    st.master_uy_homogeneous = (lam_done - 1.0) * scene.sample.height;
    st.integrals = sys.integrals();
    if (!failure.empty()) {
      out.message = "step " + std::to_string(s) + ": Newton failed after " +
                    std::to_string(scene.newton_max_cutbacks) + " step cutbacks: " + failure;
      out.wall_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return out;
    }
    out.steps.push_back(st);
    if (on_step) on_step(st);
    if (log && root)
      *log << std::setw(4) << s << std::setw(10) << st.pressure << std::setw(9)
           << st.newton_iterations << std::setw(8) << st.linear_iterations << std::setw(17)
           << std::setprecision(8) << st.slave_mean_uy << std::setw(18) << st.master_mean_uy
           << std::setprecision(6)
           << (st.cutbacks ? "  (" + std::to_string(st.cutbacks) + " cutbacks)" : "") << "\n";
  }
  out.master_uy_uniaxial = out.steps.back().master_uy_homogeneous;
  out.converged = true;
  if (gather_displacement) {
    std::vector<double> local(disc.num_dofs(), 0.0);
    auto uh = u.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (size_t l = 0; l < uh.extent(0); ++l) {
      const GO g = u.getMap()->getGlobalElement(l);
      local[2 * disc.natural(static_cast<int>(g / 2)) + g % 2] = uh(l, 0);
    }
    out.displacement.assign(local.size(), 0.0);
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, static_cast<int>(local.size()), local.data(),
                       out.displacement.data());
  }
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace slipscale::problems
