#pragma once
/// \file newton.hpp
/// \brief Newton's method with backtracking line search for a distributed nonlinear system.

#include <string>
#include <vector>

#include "assembly/tpetra_types.hpp"
#include "solvers/linear_solver.hpp"
#include "solvers/newton_options.hpp"

namespace slipscale::solvers {

/// \brief A nonlinear system R(u) = 0 on a Tpetra map.
class NonlinearProblem {
 public:
  virtual ~NonlinearProblem() = default;
  /// \brief R(u); returns false where R cannot be evaluated (e.g. a negative Jacobian).
  virtual bool residual(const Vector& u, Vector& R) = 0;
  /// \brief R(u) and the tangent ∂R/∂u.
  virtual bool residual_and_jacobian(const Vector& u, Vector& R, Teuchos::RCP<CrsMatrix>& K) = 0;
  /// \brief Optional: switch to (or back from) a tangent that counts the points at the edge of
  /// an active set (contact points within the tolerance of touching) as active, without
  /// changing R. Returns whether the problem has such a tangent. Newton switches it on when a
  /// line search failed (newton_solve, NewtonOptions::edge_tangent) and off after the next full
  /// step or at the end of the solve.
  virtual bool set_edge_tangent(bool /*on*/) { return false; }
  /// \brief Optional, for a problem with a friction cone (NewtonOptions::reversal_step): called
  /// at the start of each line search, when the last evaluation with the tangent was at the
  /// line search's origin u; the problem keeps its contact points' states there.
  virtual void begin_line_search() {}
  /// \brief Optional: after an evaluation at a trial point u − α du of the line search, the
  /// fraction f ∈ (0, 1) of α at which the first point that slipped at u and slips the other
  /// way at the trial passes the middle of its stick range (its trial traction interpolated
  /// linearly along the step); 0 where no point reversed its slip.
  virtual double reversal_fraction() const { return 0.0; }
  /// \brief Optional: whether the last evaluated state may be a Newton iterate. False where its
  /// tangent is singular by construction (the sliding test with
  /// NewtonOptions::reject_contact_free: no contact point active, and the slave, held by
  /// contact alone, free); the line search then treats the trial as one whose residual cannot
  /// be evaluated and shortens the step.
  virtual bool admissible() const { return true; }
};

struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  int linear_iterations = 0;
  std::vector<double> residual_norms;  ///< ‖R‖ before each iteration and at the end
  std::string message;                 ///< reason when not converged
  /// Trial points evaluated without the tangent because the quadratic rate predicted
  /// convergence, that then did not converge (each cost one more evaluation).
  int missed_predictions = 0;
  /// Chord steps taken after a missed prediction (the last tangent's factors reused).
  int chord_steps = 0;
  /// Whether the problem's edge tangent is on now (a failed line search switched it on; the
  /// next full step switches it off).
  bool edge_tangent = false;
  /// How often a failed line search switched the edge tangent on in this solve (at most 3).
  int edge_switches = 0;
  /// Watchdog points taken (NewtonOptions::watchdog; each counts two iterations).
  int watchdog_steps = 0;
};

/// \brief What one solve leaves for the next of a sequence (the steps of a time line): the
/// rate C = ‖R₁‖/‖R₀‖² of the last solve whose first iteration was a full step. The next
/// solve's first trial point is evaluated without the tangent where C ‖R₀‖² is within the
/// tolerance (predicts_convergence): once the periodic predictor makes the steps converge in
/// one iteration, that tangent would be discarded. A right prediction leaves every iterate as
/// it was; a wrong one costs a residual evaluation and a chord step (newton.cpp).
struct NewtonMemory {
  double rate = 0.0;  ///< C; 0: none yet
};

/// \brief Solve R(u) = 0 from the initial guess u. Convergence: ‖R‖ ≤ absolute tolerance or
/// ‖R‖ ≤ relative tolerance × max(‖R(u₀)‖, reference_scale). A failed linear solve, a residual
/// that cannot be evaluated along the whole backtracking path, or the iteration limit end it
/// with the reason in `message`; u then holds the last accepted iterate. With
/// options.edge_tangent a failed line search is retried with the problem's edge tangent
/// (NonlinearProblem::set_edge_tangent) when it has one, before it ends the solve; the edge
/// tangent stays on until the next full step (at most three times a solve). With
/// options.reversal_step a trial step that reverses a slipping point's direction is first tried
/// shortened to where that point sticks (NonlinearProblem::reversal_fraction; newton.cpp). With
/// options.watchdog a rejected full step is first followed by the Newton step from its trial
/// point, taken if it halves ‖R‖ (newton.cpp, watchdog_step).
/// `memory`, if given, is read for the first iteration's prediction and updated (NewtonMemory).
NewtonResult newton_solve(NonlinearProblem& problem, LinearSolver& linear, Vector& u,
                          const NewtonOptions& options, double reference_scale = 0.0,
                          NewtonMemory* memory = nullptr);

/// \brief Solve R(u) = 0 by pseudo-transient continuation (Kelley & Keyes 1998, SIAM J. Numer.
/// Anal. 35): iterate (D/δ_k + ∂R/∂u) Δu = −R(u_k) with D the absolute diagonal of the first
/// tangent, δ₀ = 1 and the switched evolution relaxation δ_{k+1} = δ_k ‖R_{k−1}‖/‖R_k‖, so the
/// iteration follows a damped relaxation path while ‖R‖ is large and becomes Newton's method as
/// it falls. It finds an equilibrium that Newton cannot reach from u, e.g. across a snap-through
/// where the nearby one ceases to exist; the converged u satisfies R(u) = 0 itself (the
/// pseudo-time term vanishes), so it changes the solver's path, not the equations solved.
/// Same convergence test and result as newton_solve; at most options.continuation_iterations.
NewtonResult pseudo_transient_solve(NonlinearProblem& problem, LinearSolver& linear, Vector& u,
                                    const NewtonOptions& options, double reference_scale = 0.0);

/// \brief Result of stabilized_solve: Newton's result and the stiffness c of the stabilization.
struct StabilizedResult {
  NewtonResult newton;
  double stiffness = 0.0;  ///< c = factor × the geometric mean of |∂R/∂u_ii| at u_ref
};

/// \brief Solve the stabilized system R(u) + c (u − u_ref) = 0 by Newton from u (no
/// continuation), c = factor × the geometric mean of the tangent's |diagonal| at u_ref. The
/// term is a numerical damper that ties u to the reference state (in the sliding test the
/// step's predictor: a backward-Euler inertia-like force), well posed for large enough c where
/// R(u) = 0 has no nearby solution (a snap-through); the converged u does not satisfy R(u) = 0:
/// the caller accounts for the force c (u − u_ref). Same convergence test as newton_solve.
StabilizedResult stabilized_solve(NonlinearProblem& problem, LinearSolver& linear, Vector& u,
                                  const Vector& u_ref, double factor, const NewtonOptions& options,
                                  double reference_scale = 0.0);

}  // namespace slipscale::solvers
