#include "solvers/newton.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <Kokkos_Core.hpp>
#include <Teuchos_CommHelpers.hpp>

namespace slipscale::solvers {

namespace {

/// K ← K + diag(shift) (values in place; the pattern holds the diagonal).
void add_to_diagonal(CrsMatrix& K, const Vector& shift) {
  auto local = K.getLocalMatrixDevice();
  auto rowmap = K.getRowMap()->getLocalMap();
  auto colmap = K.getColMap()->getLocalMap();
  auto d = shift.getLocalViewDevice(Tpetra::Access::ReadOnly);
  Kokkos::parallel_for(
      "slipscale::solvers::add_to_diagonal", Kokkos::RangePolicy<ExecSpace>(0, local.numRows()),
      KOKKOS_LAMBDA(const LO r) {
        const LO diag = colmap.getLocalElement(rowmap.getGlobalElement(r));
        auto row = local.row(r);
        for (LO k = 0; k < row.length; ++k)
          if (row.colidx(k) == diag) row.value(k) += d(r, 0);
      });
  Kokkos::fence();
}

NewtonResult newton_iterations(NonlinearProblem& problem, LinearSolver& linear, Vector& u,
                               const NewtonOptions& opt, double reference_scale,
                               NewtonMemory* memory);

/// The geometric mean of |K_ii| over all ranks (zero diagonals skipped): one stiffness scale.
double diagonal_scale(const CrsMatrix& K) {
  Vector d(K.getRowMap());
  K.getLocalDiagCopy(d);
  auto h = d.getLocalViewHost(Tpetra::Access::ReadOnly);
  double local[2] = {0.0, 0.0}, global[2] = {0.0, 0.0};
  for (size_t i = 0; i < h.extent(0); ++i)
    if (h(i, 0) != 0.0) local[0] += std::log(std::abs(h(i, 0))), local[1] += 1.0;
  Teuchos::reduceAll(*K.getRowMap()->getComm(), Teuchos::REDUCE_SUM, 2, local, global);
  return global[1] > 0 ? std::exp(global[0] / global[1]) : 1.0;
}

/// R̃(u) = R(u) + c (u − u_ref), ∂R̃/∂u = ∂R/∂u + c I: the stabilized system.
class StabilizedProblem : public NonlinearProblem {
 public:
  StabilizedProblem(NonlinearProblem& p, const Vector& u_ref, double c)
      : p_(p), ref_(u_ref), shift_(u_ref.getMap()) {
    shift_.putScalar(c);
  }
  bool residual(const Vector& u, Vector& R) override {
    if (!p_.residual(u, R)) return false;
    add(u, R);
    return true;
  }
  bool residual_and_jacobian(const Vector& u, Vector& R, Teuchos::RCP<CrsMatrix>& K) override {
    if (!p_.residual_and_jacobian(u, R, K)) return false;
    add(u, R);
    add_to_diagonal(*K, shift_);
    return true;
  }
  bool set_edge_tangent(bool on) override { return p_.set_edge_tangent(on); }
  void begin_line_search() override { p_.begin_line_search(); }
  double reversal_fraction() const override { return p_.reversal_fraction(); }
  // The stabilization's c I holds what R's tangent leaves free (e.g. a slave out of contact).
  bool admissible() const override { return true; }

 private:
  void add(const Vector& u, Vector& R) const {
    Vector d(u, Teuchos::Copy);
    d.update(-1.0, ref_, 1.0);
    R.elementWiseMultiply(1.0, shift_, d, 1.0);
  }
  NonlinearProblem& p_;
  const Vector& ref_;
  Vector shift_;
};

/// Whether a full Newton step from ‖R_k‖ = norm, after ‖R_{k−1}‖ = previous, lands near enough
/// the tolerance that its trial point is evaluated without the tangent: the last step's ratio
/// kept, ‖R_{k+1}‖ ≈ ‖R_k‖²/‖R_{k−1}‖ (a linear model: conservative for Newton's quadratic
/// rate, and right after a first step that mostly removed a linear part, e.g. a multiplier
/// update, where a quadratic model from that step predicts too much), within 10³ × the
/// tolerance. A converged trial point needs no tangent; one that misses takes a chord step on
/// the last tangent's factors (chord_step), which from there reaches the tolerance, so a wrong
/// prediction costs one residual evaluation instead of a tangent and its factorization. On the
/// default scene (1141 Newton iterations) 10³ against 1 (the model itself) takes 1037 tangents
/// instead of 1400 and 973 factorizations instead of 1141.
/// Without a last step to take the ratio from (the first iteration, or after a damped step) the
/// prediction is that a full step from within the same 10³ of the tolerance gets there (it
/// only asks for a reduction by 10³, which a Newton step near the solution gives): a state
/// predicted one slip period back starts there (‖R‖ ≈ 10⁻⁶ in the default scene's fourth period).
bool predicts_convergence(double previous, double norm, double tolerance) {
  constexpr double margin = 1e3;
  if (!(previous > 0.0)) return norm <= margin * tolerance;
  if (!(norm < previous)) return false;
  return norm * (norm / previous) <= margin * tolerance;
}

/// The first iteration's prediction from the last solve's rate (NewtonMemory): a full step from
/// ‖R₀‖ = norm is predicted to land at C ‖R₀‖², taken as converged only if that is within the
/// tolerance itself (no prediction without a memory or a rate). No margin, unlike the rule
/// above: C comes from another solve, and with the margin 10³ the default scene missed so often
/// (chord steps) that it took 1646 evaluations instead of 1582 and no time was saved; with none
/// it takes the same 905 iterations and 1582 evaluations, 66 of them without the tangent that
/// had one, and the same iterates (its SUMMARY bitwise that without the memory).
bool memory_predicts_convergence(const NewtonMemory* memory, double norm, double tolerance) {
  if (memory == nullptr || !(memory->rate > 0.0)) return false;
  return memory->rate * norm * norm <= tolerance;
}

/// ‖R‖ ≤ absolute tolerance or ≤ relative tolerance × scale (the documented test of both solvers).
auto convergence_test(const NewtonOptions& opt, double scale) {
  return [abs = opt.absolute_tolerance, rel = opt.relative_tolerance * scale](double n) {
    return n <= abs || n <= rel;
  };
}

}  // namespace

NewtonResult newton_solve(NonlinearProblem& problem, LinearSolver& linear, Vector& u,
                          const NewtonOptions& opt, double reference_scale, NewtonMemory* memory) {
  if (opt.continuation_iterations <= 0)
    return newton_iterations(problem, linear, u, opt, reference_scale, memory);
  Vector u0(u, Teuchos::Copy);
  NewtonResult res = newton_iterations(problem, linear, u, opt, reference_scale, memory);
  if (res.converged) return res;
  u.assign(u0);
  NewtonResult pt = pseudo_transient_solve(problem, linear, u, opt, reference_scale);
  pt.iterations += res.iterations;
  pt.linear_iterations += res.linear_iterations;
  pt.residual_norms.insert(pt.residual_norms.begin(), res.residual_norms.begin(),
                           res.residual_norms.end());
  if (!pt.converged) pt.message = res.message + "; pseudo-transient continuation: " + pt.message;
  return pt;
}

NewtonResult pseudo_transient_solve(NonlinearProblem& problem, LinearSolver& linear, Vector& u,
                                    const NewtonOptions& opt, double reference_scale) {
  NewtonResult res;
  Vector R(u.getMap()), du(u.getMap()), trial(u.getMap()), D(u.getMap()), shift(u.getMap());
  Teuchos::RCP<CrsMatrix> K;
  if (!problem.residual_and_jacobian(u, R, K)) {
    res.message = "residual cannot be evaluated at the initial guess";
    return res;
  }
  // D = the geometric mean of |K_ii| (all ranks) times the identity: the penalty-stiff contact
  // rows must not slow the relaxation of the interface (with D = |diag K| the contact nodes
  // barely move per step), and one scale keeps the path independent of the partition.
  D.putScalar(diagonal_scale(*K));
  double norm = R.norm2(), previous = norm, delta = 1.0;
  const double scale = std::max(norm, reference_scale);
  res.residual_norms.push_back(norm);
  const auto converged = convergence_test(opt, scale);
  for (int it = 0; it < opt.continuation_iterations; ++it) {
    if (converged(norm)) {
      res.converged = true;
      return res;
    }
    // A step whose residual cannot be evaluated (e.g. an inverted element) is retried with a
    // smaller pseudo-time step.
    bool evaluated = false;
    for (int tries = 0; tries < 20 && !evaluated; ++tries) {
      shift.update(1.0 / delta, D, 0.0);
      add_to_diagonal(*K, shift);
      linear.set_matrix(K);
      du.putScalar(0.0);
      const LinearSolveResult ls = linear.solve(R, du);
      res.linear_iterations += ls.iterations;
      if (!ls.converged) {
        res.message = "linear solve failed: " + ls.message;
        return res;
      }
      trial.update(1.0, u, -1.0, du, 0.0);
      Vector Rt(u.getMap());
      Teuchos::RCP<CrsMatrix> Kt;
      // A step that multiplies ‖R‖ by more than 10 overshoots the relaxation path: retried too.
      evaluated = problem.residual_and_jacobian(trial, Rt, Kt) && std::isfinite(Rt.norm2()) &&
                  Rt.norm2() <= 10.0 * norm;
      if (evaluated) {
        u.assign(trial);
        R.assign(Rt);
        K = Kt;
      } else {
        // The problem's matrix may have been (partly) overwritten: evaluate again at u.
        if (!problem.residual_and_jacobian(u, R, K)) {
          res.message = "residual cannot be evaluated at an accepted iterate";
          return res;
        }
        delta *= 0.25;
      }
    }
    if (!evaluated) {
      res.message = "no acceptable pseudo-time step (residual not evaluable or growing tenfold)";
      return res;
    }
    ++res.iterations;
    previous = norm;
    norm = R.norm2();
    res.residual_norms.push_back(norm);
    if (norm > 1e6 * scale) {
      res.message = "diverged (residual " + std::to_string(norm) + ")";
      return res;
    }
    // Switched evolution relaxation, and a growing pseudo-time step while ‖R‖ stagnates (the
    // relaxation then drifts along a soft mode at constant force; a longer step gets it there).
    const double ratio = previous / norm;
    delta = std::min(1e12, delta * std::min(10.0, ratio >= 0.95 ? std::max(ratio, 1.25) : ratio));
  }
  if (converged(norm)) {
    res.converged = true;
    return res;
  }
  std::ostringstream msg;
  msg << "no convergence in " << opt.continuation_iterations << " iterations (residual " << norm
      << ")";
  res.message = msg.str();
  return res;
}

StabilizedResult stabilized_solve(NonlinearProblem& problem, LinearSolver& linear, Vector& u,
                                  const Vector& u_ref, double factor, const NewtonOptions& opt,
                                  double reference_scale) {
  StabilizedResult out;
  Vector R(u.getMap());
  Teuchos::RCP<CrsMatrix> K;
  if (!problem.residual_and_jacobian(u_ref, R, K)) {
    out.newton.message = "residual cannot be evaluated at the reference state";
    return out;
  }
  out.stiffness = factor * diagonal_scale(*K);
  StabilizedProblem stabilized(problem, u_ref, out.stiffness);
  NewtonOptions o = opt;
  o.continuation_iterations = 0;
  out.newton = newton_iterations(stabilized, linear, u, o, reference_scale, nullptr);
  return out;
}

namespace {

/// The accepted point of a backtracking line search: its step length, ‖R‖ and whether its
/// tangent was evaluated.
struct LineSearch {
  bool accepted = false, have_jacobian = false;
  double alpha = 1.0, norm = 0.0;
  /// A watchdog point (watchdog_step): two iterations, the first to the rejected full step
  /// with ‖R‖ = trial_norm; linear_iterations of its second solve.
  bool watchdog = false;
  double trial_norm = 0.0;
  int linear_iterations = 0;
};

/// The shortest slip-reversal step tried, as a fraction of the trial step: a reversal closer to
/// the origin than 1/64 of the step is left to the halvings.
constexpr double min_reversal_fraction = 1.0 / 64;

/// The sufficient decrease of the line search (Armijo, 10⁻⁴ of the Newton slope −‖R‖ at step α).
bool sufficient_decrease(double trial_norm, double alpha, double norm) {
  return std::isfinite(trial_norm) && trial_norm <= (1.0 - 1e-4 * alpha) * norm;
}

/// After a rejected trial at step alpha: the next step, alpha × the problem's slip-reversal
/// fraction f along the trial step where it is below one half (NewtonOptions::reversal_step;
/// f = 0 without it), else alpha / 2.
double backtrack(double f, double alpha) {
  return alpha * (f > 0.0 && f < 0.5 ? std::max(f, min_reversal_fraction) : 0.5);
}

/// The watchdog (NewtonOptions::watchdog) after a rejected full step whose tangent K was
/// evaluated (trial, Rt; ‖R(trial)‖ = out.norm): the Newton step from the trial with K. Its
/// point is taken (out, trial, Rt updated; true) if it halves ‖R‖ from `norm`, the origin's,
/// or converges; its tangent is not evaluated. Else trial and Rt are left and the line search
/// backtracks from the origin (the linear solver then holds K's factors, the problem's last
/// evaluation is the watchdog point's: the caller has taken the reversal fraction before).
template <class Converged>
bool watchdog_step(NonlinearProblem& problem, LinearSolver& linear,
                   const Teuchos::RCP<CrsMatrix>& K, double norm, const Converged& converged,
                   LineSearch& out, Vector& trial, Vector& Rt) {
  Vector d(trial.getMap()), point(trial.getMap()), Rp(trial.getMap());
  linear.set_matrix(K);
  d.putScalar(0.0);
  const LinearSolveResult ls = linear.solve(Rt, d);
  out.linear_iterations = ls.iterations;
  if (!ls.converged) return false;
  point.update(1.0, trial, -1.0, d, 0.0);
  if (!problem.residual(point, Rp) || !problem.admissible()) return false;
  const double n = Rp.norm2();
  if (!std::isfinite(n) || !(n <= 0.5 * norm || converged(n))) return false;
  out = LineSearch{true, false, 1.0, n, true, out.norm, ls.iterations};
  trial.assign(point);
  Rt.assign(Rp);
  return true;
}

/// After an accepted full step (trial, Rt; ‖R‖ = out.norm) that did not converge and reversed a
/// point's slip: the step shortened to where that point sticks, taken instead (out, trial, Rt
/// updated; its tangent not evaluated) if it decreases ‖R‖ from `norm` sufficiently. Else the
/// full step stays, with the tangent evaluated there (the problem's last evaluation is then the
/// shortened one; Newton evaluates again before it ends a solve).
void try_reversal_step(NonlinearProblem& problem, const Vector& u, const Vector& du, double norm,
                       LineSearch& out, Vector& trial, Vector& Rt) {
  const double f = problem.reversal_fraction();
  if (!(f > 0.0 && f < 1.0)) return;
  const double alpha = std::max(f, min_reversal_fraction);
  Vector shortened(u.getMap()), Rs(u.getMap());
  shortened.update(1.0, u, -alpha, du, 0.0);
  if (!problem.residual(shortened, Rs) || !problem.admissible()) return;
  const double n = Rs.norm2();
  if (!sufficient_decrease(n, alpha, norm)) return;
  trial.assign(shortened);
  Rt.assign(Rs);
  out = LineSearch{true, false, alpha, n};
}

/// Backtracking on ‖R‖ along −du from u (‖R(u)‖ = norm) into trial, Rt (and K). The full step is
/// evaluated with its tangent (it is accepted almost always, and then the next iteration needs
/// no second evaluation there), unless `expect_converged` (predicts_convergence). With
/// NewtonOptions::reversal_step a trial along which a point reverses its slip is followed by
/// the step to where it sticks (backtrack, try_reversal_step).
template <class Converged>
LineSearch line_search(NonlinearProblem& problem, LinearSolver& linear, const Vector& u,
                       const Vector& du, double norm, bool expect_converged,
                       const NewtonOptions& opt, const Converged& converged, Vector& trial,
                       Vector& Rt, Teuchos::RCP<CrsMatrix>& K) {
  LineSearch out;
  const bool reversal = opt.line_search && opt.reversal_step;
  if (reversal) problem.begin_line_search();
  for (int k = 0; k <= (opt.line_search ? opt.max_backtracks : 0); ++k) {
    trial.update(1.0, u, -out.alpha, du, 0.0);
    const bool with_jacobian = k == 0 && !expect_converged;
    const bool evaluated = (with_jacobian ? problem.residual_and_jacobian(trial, Rt, K)
                                          : problem.residual(trial, Rt)) &&
                           problem.admissible();
    out.have_jacobian = with_jacobian && evaluated;
    if (evaluated) {
      out.norm = Rt.norm2();
      out.accepted = std::isfinite(out.norm) &&
                     (!opt.line_search || sufficient_decrease(out.norm, out.alpha, norm) ||
                      converged(out.norm));
    }
    if (out.accepted) {
      if (reversal && k == 0 && !converged(out.norm))
        try_reversal_step(problem, u, du, norm, out, trial, Rt);
      return out;
    }
    const double f = reversal && evaluated ? problem.reversal_fraction() : 0.0;
    if (opt.watchdog && out.have_jacobian &&
        watchdog_step(problem, linear, K, norm, converged, out, trial, Rt))
      return out;
    out.alpha = backtrack(f, out.alpha);
  }
  return out;
}

/// Switches the problem's edge tangent off when a solve that switched it on ends.
struct EdgeTangentOff {
  NonlinearProblem& problem;
  const bool& on;
  ~EdgeTangentOff() {
    if (on) problem.set_edge_tangent(false);
  }
};

/// The Newton direction du = K⁻¹ R (to the relative residual eta; 0: the solver's own);
/// false, with the reason in res, if the linear solve failed.
bool newton_direction(LinearSolver& linear, const Teuchos::RCP<CrsMatrix>& K, const Vector& R,
                      double eta, Vector& du, NewtonResult& res) {
  linear.set_matrix(K);
  du.putScalar(0.0);
  const LinearSolveResult ls = linear.solve(R, du, eta);
  res.linear_iterations += ls.iterations;
  if (!ls.converged) res.message = "linear solve failed: " + ls.message;
  return ls.converged;
}

/// After a failed line search (with NewtonOptions::edge_tangent), at most three times per solve:
/// the same iterate again with the problem's edge tangent (newton.hpp), until the next full
/// step (newton_iterations) or the end of the solve (EdgeTangentOff). Returns whether to
/// iterate again; false with res.message set if u could not be evaluated again.
bool switch_to_edge_tangent(NonlinearProblem& problem, const Vector& u, Vector& R,
                            Teuchos::RCP<CrsMatrix>& K, const NewtonOptions& opt,
                            NewtonResult& res) {
  if (!opt.edge_tangent || res.edge_tangent || res.edge_switches >= 3 ||
      !problem.set_edge_tangent(true))
    return false;
  res.edge_tangent = true;
  ++res.edge_switches;
  if (problem.residual_and_jacobian(u, R, K)) return true;
  res.message = "residual cannot be evaluated at an accepted iterate";
  return false;
}

/// After the first full step with the edge tangent: the kink is passed, and the exact tangent
/// again (the edge tangent's stiffness of points that stay open slows Newton to a linear rate:
/// 0.987 an iteration in a bilateral solve that then reached its iteration limit), evaluated at
/// the accepted iterate. False with res.message set if u could not be evaluated.
bool switch_edge_tangent_off(NonlinearProblem& problem, const Vector& u, Vector& R,
                             Teuchos::RCP<CrsMatrix>& K, NewtonResult& res) {
  problem.set_edge_tangent(false);
  res.edge_tangent = false;
  if (problem.residual_and_jacobian(u, R, K)) return true;
  res.message = "residual cannot be evaluated after an accepted step";
  return false;
}

/// After a full step whose trial point was evaluated without the tangent (predicted to converge)
/// and missed: one chord step du = K⁻¹ R(u) on the factors of the last tangent, which the
/// linear solver still holds (the trial's residual-only evaluation left them), evaluated
/// without the tangent. From a residual that small the last tangent is as good as a new one to
/// the tolerance (the chord step's contraction is O(‖Δu‖) of the last step), and it saves the
/// tangent and its factorization. Accepted (u, norm updated; true) if it converges or at least
/// halves ‖R‖; otherwise u is left and the caller evaluates the tangent there.
template <class Converged>
bool chord_step(NonlinearProblem& problem, LinearSolver& linear, Vector& u, const Vector& R,
                double& norm, const Converged& converged, Vector& du, Vector& trial,
                NewtonResult& res) {
  du.putScalar(0.0);
  const LinearSolveResult ls = linear.solve(R, du);
  res.linear_iterations += ls.iterations;
  if (!ls.converged) return false;
  trial.update(1.0, u, -1.0, du, 0.0);
  Vector Rt(u.getMap());
  if (!problem.residual(trial, Rt)) return false;
  const double n = Rt.norm2();
  if (!std::isfinite(n) || !(converged(n) || n <= 0.5 * norm)) return false;
  u.assign(trial);
  norm = n;
  ++res.iterations;
  ++res.chord_steps;
  res.residual_norms.push_back(norm);
  res.converged = converged(norm);
  return true;
}

/// R and the tangent K for the iteration after an accepted step to u (‖R(u)‖ = norm): the exact
/// tangent again after a full step with the edge tangent; the trial's own evaluation where it
/// had the tangent; else, after a full step predicted to converge that missed, a chord step
/// first (res.converged if it converged), then an evaluation. False, with res.message set,
/// where u could not be evaluated.
template <class Converged>
bool next_tangent(NonlinearProblem& problem, LinearSolver& linear, Vector& u, const LineSearch& ls,
                  bool expect_converged, const Converged& converged, Vector& R, const Vector& Rt,
                  Teuchos::RCP<CrsMatrix>& K, Vector& du, Vector& trial, double& norm,
                  double& previous, NewtonResult& res) {
  if (res.edge_tangent && ls.alpha == 1.0) return switch_edge_tangent_off(problem, u, R, K, res);
  if (ls.have_jacobian) {
    R.assign(Rt);
    return true;
  }
  if (expect_converged && ls.alpha == 1.0 &&
      chord_step(problem, linear, u, Rt, norm, converged, du, trial, res)) {
    if (res.converged) return true;
    previous = 0.0;  // a chord step's rate predicts nothing
  }
  if (problem.residual_and_jacobian(u, R, K)) return true;
  res.message = "residual cannot be evaluated after an accepted step";
  return false;
}

/// A watchdog point's first iteration (to the rejected full step) in the counts and the log.
void count_watchdog(const LineSearch& ls, int& it, NewtonResult& res) {
  ++res.iterations;
  ++it;
  ++res.watchdog_steps;
  res.linear_iterations += ls.linear_iterations;
  res.residual_norms.push_back(ls.trial_norm);
}

/// "<what> <n> (residual <norm>)" or, with a target, "<what> <n> iterations (residual <norm>,
/// target <target>)": the reasons newton_iterations gives.
std::string failure(const char* what, int n, double norm, double target = -1.0) {
  std::ostringstream msg;
  msg << what << " " << n << (target >= 0.0 ? " iterations" : "") << " (residual " << norm;
  if (target >= 0.0) msg << ", target " << target;
  msg << ")";
  return msg.str();
}

NewtonResult newton_iterations(NonlinearProblem& problem, LinearSolver& linear, Vector& u,
                               const NewtonOptions& opt, double reference_scale,
                               NewtonMemory* memory) {
  NewtonResult res;
  const EdgeTangentOff edge_off{problem, res.edge_tangent};
  Vector R(u.getMap()), du(u.getMap()), trial(u.getMap()), Rt(u.getMap());
  Teuchos::RCP<CrsMatrix> K;
  if (!problem.residual_and_jacobian(u, R, K)) {
    res.message = "residual cannot be evaluated at the initial guess";
    return res;
  }
  double norm = R.norm2(), previous = 0.0;
  const double scale = std::max(norm, reference_scale);
  res.residual_norms.push_back(norm);
  const auto converged = convergence_test(opt, scale);
  const double tolerance = std::max(opt.absolute_tolerance, opt.relative_tolerance * scale);
  for (int it = 0; it < opt.max_iterations; ++it) {
    if (converged(norm)) {
      res.converged = true;
      return res;
    }
    const double eta = opt.forcing > 0.0 ? std::min(1e-6, opt.forcing * norm / scale) : 0.0;
    if (!newton_direction(linear, K, R, eta, du, res)) return res;
    const bool expect_converged = predicts_convergence(previous, norm, tolerance) ||
                                  (it == 0 && memory_predicts_convergence(memory, norm, tolerance));
    const LineSearch ls_step =
        line_search(problem, linear, u, du, norm, expect_converged, opt, converged, trial, Rt, K);
    if (!ls_step.accepted) {
      if (switch_to_edge_tangent(problem, u, R, K, opt, res)) {
        previous = 0.0;
        continue;
      }
      if (res.message.empty())
        res.message = failure("line search failed at iteration", it + 1, norm);
      return res;
    }
    const double alpha = ls_step.watchdog ? 0.0 : ls_step.alpha, trial_norm = ls_step.norm;
    if (it == 0 && alpha == 1.0 && memory) memory->rate = trial_norm / (norm * norm);
    u.assign(trial);
    ++res.iterations;
    if (ls_step.watchdog) count_watchdog(ls_step, it, res);
    if (expect_converged && !converged(trial_norm)) ++res.missed_predictions;
    previous = alpha == 1.0 ? norm : 0.0;  // the rate of a damped step predicts nothing
    norm = trial_norm;
    res.residual_norms.push_back(norm);
    if (converged(norm)) {
      res.converged = true;
      return res;
    }
    if (!next_tangent(problem, linear, u, ls_step, expect_converged, converged, R, Rt, K, du, trial,
                      norm, previous, res) ||
        res.converged)
      return res;
  }
  if (converged(norm)) {
    res.converged = true;
    return res;
  }
  res.message = failure("no convergence in", opt.max_iterations, norm, tolerance);
  return res;
}

}  // namespace

}  // namespace slipscale::solvers
