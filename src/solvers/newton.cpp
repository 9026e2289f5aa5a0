#include "solvers/newton.hpp"

#include <cmath>
#include <sstream>

namespace slipscale::solvers {

NewtonResult newton_solve(NonlinearProblem& problem, LinearSolver& linear, Vector& u,
                          const NewtonOptions& opt, double reference_scale) {
  NewtonResult res;
  Vector R(u.getMap()), du(u.getMap()), trial(u.getMap()), Rt(u.getMap());
  Teuchos::RCP<CrsMatrix> K;
  if (!problem.residual_and_jacobian(u, R, K)) {
    res.message = "residual cannot be evaluated at the initial guess";
    return res;
  }
  double norm = R.norm2();
  const double scale = std::max(norm, reference_scale);
  res.residual_norms.push_back(norm);
  auto converged = [&](double n) {
    return n <= opt.absolute_tolerance || n <= opt.relative_tolerance * scale;
  };
  for (int it = 0; it < opt.max_iterations; ++it) {
    if (converged(norm)) {
      res.converged = true;
      return res;
    }
    linear.set_matrix(K);
    du.putScalar(0.0);
    const LinearSolveResult ls = linear.solve(R, du);
    res.linear_iterations += ls.iterations;
    if (!ls.converged) {
      res.message = "linear solve failed: " + ls.message;
      return res;
    }
    // Backtracking on ‖R‖ along −du. The full step is evaluated with its tangent (it is
    // accepted almost always, and then the next iteration needs no second evaluation there).
    double alpha = 1.0, trial_norm = 0.0;
    bool accepted = false, have_jacobian = false;
    for (int k = 0; k <= (opt.line_search ? opt.max_backtracks : 0); ++k) {
      trial.update(1.0, u, -alpha, du, 0.0);
      const bool evaluated =
          k == 0 ? problem.residual_and_jacobian(trial, Rt, K) : problem.residual(trial, Rt);
      have_jacobian = k == 0 && evaluated;
      if (evaluated) {
        trial_norm = Rt.norm2();
        if (std::isfinite(trial_norm) &&
            (!opt.line_search || trial_norm <= (1.0 - 1e-4 * alpha) * norm ||
             converged(trial_norm)))
          accepted = true;
      }
      if (accepted) break;
      alpha *= 0.5;
    }
    if (!accepted) {
      std::ostringstream msg;
      msg << "line search failed at iteration " << it + 1 << " (residual " << norm << ")";
      res.message = msg.str();
      return res;
    }
    u.assign(trial);
    ++res.iterations;
    norm = trial_norm;
    res.residual_norms.push_back(norm);
    if (converged(norm)) {
      res.converged = true;
      return res;
    }
    if (have_jacobian) {
      R.assign(Rt);
    } else if (!problem.residual_and_jacobian(u, R, K)) {
      res.message = "residual cannot be evaluated after an accepted step";
      return res;
    }
  }
  if (converged(norm)) {
    res.converged = true;
    return res;
  }
  std::ostringstream msg;
  msg << "no convergence in " << opt.max_iterations << " iterations (residual " << norm
      << ", target " << std::max(opt.absolute_tolerance, opt.relative_tolerance * scale) << ")";
  res.message = msg.str();
  return res;
}

}  // namespace slipscale::solvers
