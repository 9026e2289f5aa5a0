#include "contact/enforcement.hpp"

namespace slipscale::contact {

namespace {

void record(const solvers::NewtonResult& nr, EnforcementResult& out) {
  out.newton_its += nr.iterations;
  out.linear_its += nr.linear_iterations;
  out.residual_norms.push_back(nr.residual_norms);
}

/// Last resort at the smallest step: R(u) + c (u − u_pred) = 0, a numerical damper towards the
/// predictor (a backward-Euler inertia-like force: the snap is spread over steps), c grown
/// tenfold until Newton converges. The step is then not in equilibrium; its force and power are
/// reported (series.csv `stabilization`, `stabilization_power`).
solvers::NewtonResult stabilized(assembly::MechanicsProblem& prob, solvers::LinearSolver& linear,
                                 Vector& u, const Vector& u_start, const Vector& u_pred,
                                 const EnforcementSettings& st, const std::string& failure,
                                 EnforcementResult& out) {
  for (;;) {
    const auto sr = solvers::stabilized_solve(prob, linear, u, u_pred, out.stabilization, st.newton,
                                              st.reference_scale);
    solvers::NewtonResult nr = sr.newton;
    record(nr, out);
    out.stabilization_stiffness = sr.stiffness;
    if (nr.converged) return nr;
    if (out.stabilization * 10.0 > st.fallbacks.max_stabilization * (1 + 1e-12)) {
      nr.message = failure + "; stabilized Newton (factor " + std::to_string(out.stabilization) +
                   "): " + nr.message;
      return nr;
    }
    out.stabilization *= 10.0;
    u.assign(u_start);
  }
}

/// One Newton solve at fixed multipliers, with the fallbacks at the smallest step: at the
/// smallest step Newton may fail because the nearby equilibrium has ceased to exist (a
/// snap-through of an elastic pair): pseudo-transient continuation then looks for the
/// equilibrium the system snaps to (not right after a stabilized step: the snap is then under
/// way), and the stabilized step is the last resort.
solvers::NewtonResult solve_at_fixed_multipliers(assembly::MechanicsProblem& prob,
                                                 solvers::LinearSolver& linear, Vector& u,
                                                 const Vector& u_pred,
                                                 const EnforcementSettings& st,
                                                 EnforcementResult& out) {
  const Vector u_start(u, Teuchos::Copy);
  solvers::NewtonResult nr;
  std::string failure;
  if (out.stabilization == 0.0) {
    solvers::NewtonOptions o = st.newton;
    if (st.last_level && !st.previous_stabilized)
      o.continuation_iterations = st.fallbacks.continuation_iterations;
    nr = solvers::newton_solve(prob, linear, u, o, st.reference_scale, st.newton_memory);
    record(nr, out);
    if (nr.converged || !st.last_level || !(st.fallbacks.stabilization > 0.0)) return nr;
    failure = nr.message;
    out.stabilization = st.fallbacks.stabilization;
    u.assign(u_start);
  }
  return stabilized(prob, linear, u, u_start, u_pred, st, failure, out);
}

}  // namespace

EnforcementResult enforce_contact(MortarContact& contact, assembly::MechanicsProblem& prob,
                                  solvers::LinearSolver& linear, Vector& u, const Vector& u_pred,
                                  const EnforcementSettings& st) {
  const ContactOptions& opt = contact.options();
  EnforcementResult out;
  bool ok = false, grown = false, may_grow = true;
  double previous_violation = 0.0;
  Vector u_solved(u, Teuchos::Copy);  // the last converged solve's u
  contact.set_penalty_factor(out.penalty_factor);
  for (int aug = 0; aug < opt.max_augmentations; ++aug) {
    prob.apply_dirichlet(u);
    const solvers::NewtonResult nr = solve_at_fixed_multipliers(prob, linear, u, u_pred, st, out);
    if (!nr.converged && grown) {
      // The solve right after a penalty growth failed: back to the penalty and the state of the
      // last solve (the multipliers are that solve's update) and on without growth.
      out.penalty_factor /= opt.penalty_growth;
      contact.set_penalty_factor(out.penalty_factor);
      u.assign(u_solved);
      grown = may_grow = false;
      continue;
    }
    if (!nr.converged) {
      out.failure = nr.message;
      if (!prob.last_failure().empty()) out.failure += " (" + prob.last_failure() + ")";
      break;
    }
    u_solved.assign(u);
    ++out.augmentations;
    out.violation = contact.augment();
    if (out.violation <= opt.tolerance) {
      ok = true;
      break;
    }
    grown = may_grow && aug > 0 && out.violation > 0.25 * previous_violation &&
            out.penalty_factor * opt.penalty_growth <= opt.max_penalty_factor * (1 + 1e-12);
    if (grown) {
      out.penalty_factor *= opt.penalty_growth;
      contact.set_penalty_factor(out.penalty_factor);
    }
    previous_violation = out.violation;
  }
  contact.set_penalty_factor(1.0);
  if (!ok && out.failure.empty())
    out.failure = "augmented Lagrangian: constraint violation " + std::to_string(out.violation) +
                  " µm after " + std::to_string(opt.max_augmentations) + " updates (tolerance " +
                  std::to_string(opt.tolerance) + ")";
  return out;
}

}  // namespace slipscale::contact
