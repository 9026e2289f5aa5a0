#include "problems/sliding.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_TimeMonitor.hpp>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <ostream>

#include "assembly/face_loads.hpp"
#include "assembly/mechanics_problem.hpp"
#include "contact/mortar_contact.hpp"
#include "geometry/sample.hpp"
#include "problems/scene_options.hpp"
#include "thermal/thermal_phase.hpp"

namespace slipscale::problems {

using geometry::Face;

namespace {

constexpr double gamma1_local = 0.5;  // γ⁽¹⁾ of DESIGN.md §1.5; γ⁽²⁾ = 1 − γ⁽¹⁾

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

/// The thermal phase's columns of a series.csv row.
std::vector<std::pair<std::string, double>> step_row_thermal(const SlidingStep& s) {
  const thermal::ThermalStep& h = s.heat;
  return {{"jump", h.jump},
          {"contact_jump", h.contact_jump},
          {"contact_heat", h.contact_heat},
          {"outflow", h.outflow},
          {"heat_balance", h.balance},
          {"mean_theta_slave", h.mean_slave},
          {"mean_theta_master", h.mean_master},
          {"heat_sources", h.sources},
          {"heat_storage", h.storage},
          {"thermal_linear_its", h.linear_iterations}};
}

double counter_seconds(const std::string& name) {
  auto t = Teuchos::TimeMonitor::lookupCounter(name);
  return t.is_null() ? 0.0 : t->totalElapsedTime();
}

}  // namespace

std::vector<std::pair<std::string, double>> step_row(const SlidingStep& s, const io::Scene& scene) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double F = s.F_fric + s.V1 + s.V2;
  const double g1 = gamma1_local, g2 = 1.0 - gamma1_local;
  const bool drag = s.dragging && F > 0.0;
  std::vector<std::pair<std::string, double>> row = {
      {"step", s.step},
      {"t", s.t},
      {"t_over_T0", s.t / scene.T0},
      {"pressure", s.pressure},
      {"slip", s.slip},
      {"k_m", s.pressure > 0 ? s.t_T / s.pressure : nan},
      {"k_d", s.dragging ? F / (scene.pressure * scene.velocity) : nan},
      {"F_bar", F},
      {"F_fric", s.F_fric},
      {"V1", s.V1},
      {"V2", s.V2},
      {"gamma1", drag ? (g1 * s.F_fric + s.V1) / F : nan},
      {"gamma2", drag ? (g2 * s.F_fric + s.V2) / F : nan},
      {"He1", s.He1},
      {"Hv1", s.Hv1},
      {"He2", s.He2},
      {"Hv2", s.Hv2},
      {"contact_fraction", s.contact_fraction},
      {"max_penetration", s.max_penetration},
      {"t_T", s.t_T},
      {"contact_t_T", s.contact_t_T},
      {"normal_force", s.normal_force},
      {"newton_its", s.newton_its},
      {"linear_its", s.linear_its},
      {"augmentations", s.augmentations},
      {"cutbacks", s.cutbacks},
      {"violation", s.violation},
      {"penalty_factor", s.penalty_factor},
      {"stabilization", s.stabilization},
      {"stabilization_force", s.stabilization_force},
      {"stabilization_power", s.stabilization_power}};
  if (scene.want_temperature_jump)
    for (auto& kv : step_row_thermal(s)) row.push_back(kv);
  return row;
}

void average(const io::Scene& scene, SlidingResult& r) {
  const double t0 = scene.average_start, t1 = scene.average_start + scene.average_duration;
  const double eps = 1e-9 * scene.T0;
  auto window = [&](double from, double to) {
    std::map<std::string, double> a;
    double T = 0.0, pen = 0.0;
    for (const SlidingStep& s : r.steps) {
      if (!s.dragging || s.t_drag - s.dt < from - eps || s.t_drag > to + eps) continue;
      T += s.dt;
      a["t_T"] += s.t_T * s.dt;
      a["F_fric"] += s.F_fric * s.dt;
      a["V1"] += s.V1 * s.dt;
      a["V2"] += s.V2 * s.dt;
      a["He1"] += s.He1 * s.dt;
      a["Hv1"] += s.Hv1 * s.dt;
      a["He2"] += s.He2 * s.dt;
      a["Hv2"] += s.Hv2 * s.dt;
      a["contact_fraction"] += s.contact_fraction * s.dt;
      if (s.thermal) {
        a["theta_c"] += s.heat.jump * s.dt;
        a["contact_jump"] += s.heat.contact_jump * s.dt;
        a["contact_heat"] += s.heat.contact_heat * s.dt;
        a["outflow"] += s.heat.outflow * s.dt;
      }
      pen = std::max(pen, s.max_penetration);
    }
    if (T <= 0.0) return std::map<std::string, double>{};
    for (auto& kv : a) kv.second /= T;
    a["max_penetration"] = pen;
    a["window"] = T;
    const double F = a["F_fric"] + a["V1"] + a["V2"];
    a["F_bar"] = F;
    a["k_m"] = a["t_T"] / scene.pressure;
    a["k_d"] = F / (scene.pressure * scene.velocity);
    return a;
  };
  auto a = window(t0, t1);
  if (a.empty()) return;
  const double F = a["F_bar"];
  const double g1 = gamma1_local, g2 = 1.0 - gamma1_local;
  a["gamma1_F"] = g1 * a["F_fric"] / F;
  a["gamma1_V"] = a["V1"] / F;
  a["gamma2_F"] = g2 * a["F_fric"] / F;
  a["gamma2_V"] = a["V2"] / F;
  a["gamma1"] = a["gamma1_F"] + a["gamma1_V"];  // (3.27), split (6.4)
  a["gamma2"] = a["gamma2_F"] + a["gamma2_V"];
  a.erase("t_T");
  a.erase("window");
  r.averages = a;
  r.identities["k_d_vs_k_m"] = (a["k_d"] - a["k_m"]) / a["k_m"];
  r.identities["gamma_sum"] = a["gamma1"] + a["gamma2"];
  if (a.count("theta_c")) {
    // (3.25)–(3.26): h̄⁽¹⁾ = h̄ᶜ + γ̄⁽¹⁾F̄ into the slave, h̄⁽²⁾ = −h̄ᶜ + γ̄⁽²⁾F̄ into the master,
    // with the conducted flux across the interface and the flux leaving the master as computed.
    const double h1 = a["contact_heat"] + a["gamma1"] * F, h2 = -a["outflow"] + a["gamma2"] * F;
    r.identities["heat_flux_sum"] = (h1 + h2 - F) / F;
  }
  r.running_times.clear();
  r.running_k_m.clear();
  r.running_k_d.clear();
  r.running_jump.clear();
  r.running_gamma1.clear();
  for (double c = t0 + scene.T0; c <= t1 + eps; c += scene.T0) {
    auto w = window(t0, c);
    if (w.empty()) continue;
    r.running_times.push_back(c / scene.T0);
    r.running_k_m.push_back(w["k_m"]);
    r.running_k_d.push_back(w["k_d"]);
    r.running_gamma1.push_back((gamma1_local * w["F_fric"] + w["V1"]) / w["F_bar"]);
    if (w.count("theta_c")) r.running_jump.push_back(w["theta_c"]);
  }
}

namespace {

/// Lagrange extrapolation on equal steps of order q (1–3): out = (1 + q) newest + Σ_j c_qj
/// older[j] with c = (−1); (−3, 1); (−6, 4, −1).
template <class State>
void extrapolate(int q, const Vector& newest, const State* older, Vector& out) {
  static const double c[3][3] = {{-1.0, 0.0, 0.0}, {-3.0, 1.0, 0.0}, {-6.0, 4.0, -1.0}};
  out.update(1.0 + q, newest, 0.0);
  for (int j = 0; j < q; ++j) out.update(c[q - 1][j], older[j].u, 1.0);
}

}  // namespace

SlidingResult run_sliding(const io::Scene& scene, Teuchos::RCP<const Comm> comm, std::ostream* log,
                          const std::function<void(const SlidingStep&)>& on_step) {
  const auto wall0 = std::chrono::steady_clock::now();
  const bool root = comm->getRank() == 0;
  SlidingResult out;
  // 1. Samples, numbering, partition, Tpetra objects; the contact faces couple all-to-all.
  const geometry::Sample sample = geometry::build_sample(scene.sample);
  assembly::Discretization disc({&sample.bodies[0], &sample.bodies[1]}, comm->getSize(),
                                comm->getRank());
  assembly::FESystem sys(disc, comm, 0, {contact::MortarContact::face_dofs(disc)});
  out.num_dofs = disc.num_dofs();
  assembly::MechanicsProblem prob(sys, scene.materials);
  contact::MortarContact contact(disc, sys.owned_map(), scene.contact);
  prob.set_extra_terms(
      [&](const Vector& u, Vector& R, bool with_matrix) { contact.add(u, sys, R, with_matrix); });
  const double L = scene.sample.length;
  auto unit =
      assembly::face_traction(sys, 0, Face::top, 0.0, -1.0);  // dead load −t̄_N on the outer face
  auto slave_y = body_mask(disc, sys.owned_map(), 0, 1);

  // The thermal phase (DESIGN.md §1.6 step 2, §1.9): only when ϑ̄_c is requested.
  std::unique_ptr<thermal::ThermalPhase> thermal_phase;
  if (scene.want_temperature_jump)
    thermal_phase = std::make_unique<thermal::ThermalPhase>(
        sys, scene.thermal, std::vector<double>{scene.materials[0].theta, scene.materials[1].theta},
        scene.materials[0].law.theta0);
  // 2. Solvers.
  solvers::LinearSolver linear(scene.linear_solver);
  linear.set_near_nullspace(prob.rigid_body_modes(), prob.node_coordinates(), 2);
  const solvers::NewtonOptions nopt = newton_options(scene);

  // 3. The time line (DESIGN.md §1.3): ramp of t̄_N over ramp_time without slip, then dragging.
  const int n_ramp = scene.ramp_steps;
  const int n_drag =
      scene.drag_time > 0
          ? std::max(1, static_cast<int>(std::lround(scene.drag_time / scene.time_step)))
          : 0;
  const double dt_ramp = scene.ramp_time / n_ramp;
  const double dt_drag = n_drag ? scene.drag_time / n_drag : 0.0;
  auto time_of = [&](int k) {  // end of nominal step k (k = 0: start)
    return k <= n_ramp ? k * dt_ramp : scene.ramp_time + (k - n_ramp) * dt_drag;
  };
  auto pressure_at = [&](double t) {
    return t >= scene.ramp_time ? scene.pressure : scene.pressure * t / scene.ramp_time;
  };
  auto drag_at = [&](double t) { return scene.velocity * std::max(0.0, t - scene.ramp_time); };
  const double eps_t = 1e-12 * scene.T0;
  // Newton's relative tolerance refers to the full load (ramp steps with small loads are not
  // held to a tighter absolute standard than the rest).
  const double full_load = scene.pressure * unit->norm2();

  Vector u(sys.owned_map()), u_committed(sys.owned_map()), f(sys.owned_map()), R(sys.owned_map());
  struct PastState {
    Vector u;
    double dt;
  };
  std::vector<PastState> history;  // newest first, at most 4
  bool previous_dragging = false;
  bool previous_stabilized = false;
  double t_done = 0.0;
  int step_index = 0;
  bool first = true;
  if (log && root)
    *log << "sliding test: " << out.num_dofs << " dofs, ramp " << n_ramp << " steps, dragging "
         << n_drag << " steps of " << dt_drag / scene.T0 << " T0, contact "
         << (scene.contact.enforcement == contact::Enforcement::penalty ? "penalty"
                                                                        : "augmented Lagrangian")
         << " (eps_N " << scene.contact.penalty << ", k0 " << scene.contact.friction << ")\n";
  for (int k = 1; k <= n_ramp + n_drag; ++k) {
    const double t_target = time_of(k);
    const double dt_nominal = t_target - time_of(k - 1);
    // The onset of dragging (stick → slip over the whole contact) is taken in quarter steps.
    const int base = k == n_ramp + 1 ? 2 : 0;
    int level = base, cutbacks = 0;
    while (t_done < t_target - eps_t) {
      const double dt = std::min(dt_nominal * std::ldexp(1.0, -level), t_target - t_done);
      const double t_to = t_done + dt;
      SlidingStep st;
      st.t = t_to;
      st.dt = dt;
      st.dragging = t_to > scene.ramp_time + eps_t;
      st.t_drag = std::max(0.0, t_to - scene.ramp_time);
      st.pressure = pressure_at(t_to);
      st.slip = drag_at(t_to);
      // Boundary conditions of this step (DESIGN.md §1.3).
      prob.clear_dirichlet();
      auto zero = [](double, double) { return 0.0; };
      prob.prescribe_face(1, Face::bottom, 0, zero);
      prob.prescribe_face(1, Face::bottom, 1, zero);
      const double ux = st.slip;
      prob.prescribe_face(0, Face::top, 0, [ux](double, double) { return ux; });
      f.update(st.pressure, *unit, 0.0);
      prob.set_external_force(f);
      prob.set_time_step(dt);
      contact.begin_step(u_committed);
      const auto saved = contact.multipliers();
      // Predictor: the slave moves rigidly with its outer face; at the very first step it is
      // lowered rigidly until contact carries the load (the slave is held by contact alone).
      // Linear extrapolation in time of the last two accepted states (within the ramp, and
      // while dragging: it carries the moving contact zone along); the first step of each
      // phase starts from the last state (at the onset of dragging that is a sticking
      // interface, from which Newton finds the stick/slip split more reliably than from a
      // rigidly shifted, fully slipping slave).
      // While dragging, where the last steps had this step's length, the extrapolation is of
      // order q ≤ 3 through the last q + 1 states (Lagrange on equal steps: coefficients
      // 2, −1; 3, −3, 1; 4, −6, 4, −1), q chosen as the order that would have predicted the
      // last state best: in smooth sliding the contact zone travels with the slip and each
      // order cuts the predictor's residual about tenfold (default scene, steady sliding:
      // ‖R‖ 5.4 → 0.7 → 0.08 for q = 1, 2, 3, and 5 → 2 Newton iterations per step), while
      // after a snap-through (elastic pairs) a high order would extrapolate the jump.
      u.assign(u_committed);
      if (!history.empty() && st.dragging == previous_dragging) {
        auto equal = [&](int j, double h) { return std::abs(history[j].dt - h) <= 1e-9 * h; };
        const int n = static_cast<int>(history.size());
        int q = 0;                              // orders usable for this step
        const int q_max = st.dragging ? 3 : 1;  // the ramp's contact zone grows in jumps
        while (q < n && q < q_max && equal(q, dt)) ++q;
        if (q == 0) {
          const double r = std::min(1.0, dt / history[0].dt);  // never amplify after a cutback
          u.update(-r, history[0].u, 1.0 + r);
        } else {
          // Order test on the last state: predict u_n from history[0..k] (equal steps).
          int best = 1;
          double best_error = std::numeric_limits<double>::infinity();
          Vector trial(u.getMap());
          for (int k = 1; k <= q && k < n; ++k) {
            bool ok_steps = true;
            for (int j = 0; j <= k; ++j) ok_steps = ok_steps && equal(j, history[0].dt);
            if (!ok_steps) break;
            extrapolate(k, history[0].u, &history[1], trial);
            trial.update(-1.0, u_committed, 1.0);
            const double e = trial.norm2();
            if (e < best_error) best_error = e, best = k;
          }
          extrapolate(best, u_committed, &history[0], u);
        }
      }
      if (first) u.update(-contact.rigid_approach(u, st.pressure * L), *slave_y, 1.0);
      // Augmented Lagrangian: Newton at fixed multipliers, then update them, until the
      // constraint violation is below the tolerance (penalty: one solve).
      bool ok = false;
      std::string failure;
      double factor = 1.0, previous_violation = 0.0;
      contact.set_penalty_factor(factor);
      prob.apply_dirichlet(u);
      Vector u_pred(u, Teuchos::Copy);
      const bool last_level = level == base + scene.newton_max_cutbacks;
      double stabilization = 0.0;  // factor of the stabilization in use (0: none)
      for (int aug = 0; aug < scene.contact.max_augmentations; ++aug) {
        prob.apply_dirichlet(u);
        const Vector u_start(u, Teuchos::Copy);
        solvers::NewtonResult nr;
        if (stabilization == 0.0) {
          // At the smallest step Newton may fail because the nearby equilibrium has ceased to
          // exist (a snap-through of an elastic pair): pseudo-transient continuation then looks
          // for the equilibrium the system snaps to (not right after a stabilized step: the
          // snap is then under way).
          solvers::NewtonOptions o = nopt;
          if (last_level && !previous_stabilized)
            o.continuation_iterations = scene.newton_continuation_iterations;
          nr = solvers::newton_solve(prob, linear, u, o, full_load);
          st.newton_its += nr.iterations;
          st.linear_its += nr.linear_iterations;
          st.residual_norms.push_back(nr.residual_norms);
          if (!nr.converged && last_level && scene.newton_stabilization > 0.0) {
            failure = nr.message;
            stabilization = scene.newton_stabilization;
            u.assign(u_start);
          }
        }
        if (stabilization > 0.0) {
          // Last resort: R(u) + c (u − u_pred) = 0, a numerical damper towards the predictor
          // (a backward-Euler inertia-like force: the snap is spread over steps), c grown
          // tenfold until Newton converges. The step is then not in equilibrium; its force
          // and power are reported (series.csv `stabilization`, `stabilization_power`).
          for (;;) {
            const auto sr =
                solvers::stabilized_solve(prob, linear, u, u_pred, stabilization, nopt, full_load);
            nr = sr.newton;
            st.newton_its += nr.iterations;
            st.linear_its += nr.linear_iterations;
            st.residual_norms.push_back(nr.residual_norms);
            st.stabilization_stiffness = sr.stiffness;
            if (nr.converged) break;
            if (stabilization * 10.0 > scene.newton_max_stabilization * (1 + 1e-12)) {
              nr.message = failure + "; stabilized Newton (factor " +
                           std::to_string(stabilization) + "): " + nr.message;
              break;
            }
            stabilization *= 10.0;
            u.assign(u_start);
          }
        }
        if (!nr.converged) {
          failure = nr.message;
          if (!prob.last_failure().empty()) failure += " (" + prob.last_failure() + ")";
          break;
        }
        failure.clear();  // a fallback succeeded
        ++st.augmentations;
        st.violation = contact.augment();
        if (st.violation <= scene.contact.tolerance) {
          ok = true;
          break;
        }
        // Method of multipliers with penalty growth (Bertsekas 1982, §2.2; Nocedal & Wright
        // 2006, Alg. 17.4): an update that does not reduce the violation fourfold — typically a
        // point cycling between stick and slip or in and out of contact, whose cycle the
        // multiplier update alone does not close — multiplies ε_N and ε_T. The cycle's amplitude
        // in length shrinks with 1/ε; the accepted state still meets the same tolerance.
        if (aug > 0 && st.violation > 0.25 * previous_violation &&
            factor * scene.contact.penalty_growth <=
                scene.contact.max_penalty_factor * (1 + 1e-12)) {
          factor *= scene.contact.penalty_growth;
          contact.set_penalty_factor(factor);
        }
        previous_violation = st.violation;
      }
      st.penalty_factor = factor;
      st.stabilization = stabilization;
      contact.set_penalty_factor(1.0);
      if (!ok && failure.empty())
        failure = "augmented Lagrangian: constraint violation " + std::to_string(st.violation) +
                  " µm after " + std::to_string(scene.contact.max_augmentations) +
                  " updates (tolerance " + std::to_string(scene.contact.tolerance) + ")";
      if (!ok) {
        contact.set_multipliers(saved);
        if (++level > base + scene.newton_max_cutbacks) {
          out.message = "step " + std::to_string(k) +
                        " (t/T0 = " + std::to_string(t_to / scene.T0) + "): no convergence after " +
                        std::to_string(scene.newton_max_cutbacks) + " step cutbacks: " + failure;
          out.wall_seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
          if (log && root) *log << "slipscale: " << out.message << "\n";
          return out;
        }
        ++cutbacks;
        if (log && root) *log << "step " << k << ": " << failure << "; halving the step\n";
        continue;
      }
      // Accepted: reactions of the outer face (unreduced residual), dissipation, heating.
      // The contact is not evaluated again: its pressures, tractions, states and slips stay
      // those of the converged solve, in equilibrium with the load (re-evaluating after the
      // multiplier update would give p + (p − λₙ), off by up to ε_N × tolerance), and they are
      // what the frictional power, the traction history and the thermal phase use.
      prob.bulk_residual(u, R);
      st.t_T = assembly::face_sum(disc, *comm, R, 0, Face::top, 0) / L;
      st.k_m = st.pressure > 0 ? st.t_T / st.pressure : 0.0;
      if (st.stabilization > 0.0) {
        // The stabilization force f = c (u − u_pred): its norm relative to the load, and its
        // power f·(u − uₙ)/Δt per length (energy the damper took out of the step).
        Vector force(u, Teuchos::Copy), increment(u, Teuchos::Copy);
        force.update(-st.stabilization_stiffness, u_pred, st.stabilization_stiffness);
        increment.update(-1.0, u_committed, 1.0);
        st.stabilization_force = force.norm2() / full_load;
        st.stabilization_power = force.dot(increment) / dt / L;
      }
      contact.commit(dt);
      st.F_fric = contact.friction_power() / L;
      const auto& I = sys.integrals();
      st.V1 = (I[0].viscous + I[0].damage) / L;
      st.V2 = (I[1].viscous + I[1].damage) / L;
      st.He1 = I[0].heating_e / L;
      st.Hv1 = I[0].heating_v / L;
      st.He2 = I[1].heating_e / L;
      st.Hv2 = I[1].heating_v / L;
      double surface = 0.0;  // the slave face's reference arc length Σ_A w_A⁰
      for (double w : contact.weight0()) surface += w;
      st.contact_fraction = contact.contact_length() / surface;
      st.max_penetration = contact.max_penetration();
      st.normal_force = contact.normal_force() / L;
      st.contact_t_T = contact.tangential_force() / L;
      st.cutbacks = cutbacks;
      cutbacks = 0;
      if (thermal_phase) {
        // Thermal phase on the frozen configuration, pressure and active set of this step; it
        // never feeds back (exact staggering, paper §4.2).
        try {
          // Transient modes start at the onset of dragging from the stationary field at full load
          // (the ramp is the two-phase test's). Coupled variant (DESIGN.md §1.7): with the
          // step's dissipation as heat sources, and the temperatures go to the materials of the
          // next step.
          const bool coupled = scene.thermal.coupled && st.dragging;
          st.heat = coupled ? thermal_phase->solve_coupled(u, contact, dt, gamma1_local)
                    : scene.thermal.transient && st.dragging
                        ? thermal_phase->solve_transient(u, contact, dt)
                        : thermal_phase->solve(u, contact);
          if (coupled)
            for (int b = 0; b < 2; ++b)
              sys.set_point_temperatures(b, thermal_phase->point_temperatures(b));
          st.thermal = true;
        } catch (const std::exception& e) {
          out.message = "step " + std::to_string(k) +
                        " (t/T0 = " + std::to_string(t_to / scene.T0) + "): " + e.what();
          out.wall_seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
          if (log && root) *log << "slipscale: " << out.message << "\n";
          return out;
        }
      }
      prob.commit(u);
      // History of the phase for the predictor: history[j] = the state before the last j + 1
      // accepted steps and that step's length (the first step's rigid approach is no trend).
      if (first || st.dragging != previous_dragging) history.clear();
      if (!first) {
        if (history.size() == 4) history.pop_back();
        history.insert(history.begin(), {Vector(u_committed, Teuchos::Copy), dt});
      }
      previous_dragging = st.dragging;
      previous_stabilized = st.stabilization > 0.0;
      u_committed.assign(u);
      t_done = t_to;
      first = false;
      st.step = ++step_index;
      out.steps.push_back(st);
      if (on_step) on_step(out.steps.back());
    }
  }
  out.converged = true;
  out.num_segments = contact.num_segments();
  average(scene, out);
  out.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  out.timings["element assembly and material update"] =
      counter_seconds("slipscale: element assembly");
  out.timings["contact search and mortar integration"] = counter_seconds("slipscale: contact");
  out.timings["linear solver setup"] = counter_seconds("slipscale: linear setup");
  out.timings["linear solve"] = counter_seconds("slipscale: linear solve");
  if (thermal_phase) {
    out.timings["thermal assembly"] = counter_seconds("slipscale: thermal assembly");
    out.timings["thermal contact"] = counter_seconds("slipscale: thermal contact");
    out.timings["thermal solve"] = counter_seconds("slipscale: thermal solve");
  }
  return out;
}

}  // namespace slipscale::problems
