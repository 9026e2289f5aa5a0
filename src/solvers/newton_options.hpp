#pragma once
/// \file newton_options.hpp
/// \brief Settings of Newton's method and of the fallbacks a time-stepping loop tries when it
/// fails (step cutbacks, pseudo-transient continuation, stabilization). No Tpetra here, so a
/// scene can hold them.

namespace slipscale::solvers {

/// \brief Newton's method (newton_solve): iteration limit, convergence test, line search.
struct NewtonOptions {
  int max_iterations = 25;
  double relative_tolerance = 1e-10;  ///< on ‖R‖ relative to the reference scale
  double absolute_tolerance = 1e-12;  ///< on ‖R‖
  bool line_search = true;
  int max_backtracks = 10;
  /// Pseudo-transient continuation (see pseudo_transient_solve) when Newton fails: at most this
  /// many iterations from Newton's initial guess; 0 = off.
  int continuation_iterations = 0;
  /// Inexact Newton (Dembo, Eisenstat & Steihaug 1982; Eisenstat & Walker 1996): iteration k
  /// asks the linear solver for the relative residual η_k = min(1e-6, forcing · ‖R_k‖/scale)
  /// (scale as in the convergence test), so η_k = O(‖R_k‖) keeps the quadratic rate while early
  /// iterations do not solve to 1e-12 a linearization about to be discarded. The cap 1e-6: the
  /// penalty-stiff contact rows make a looser relative residual a poor step for the soft bulk
  /// (with 1e-2 the default scene needed 480 cutbacks in 1 T₀). Only an iterative
  /// solve uses it (LinearSolver::solve); convergence is always judged on the true ‖R‖.
  /// 0 = every linear solve to the solver's own tolerance.
  double forcing = 0.0;
  /// After a failed line search, go on from the same iterate with the problem's edge tangent
  /// (NonlinearProblem::set_edge_tangent), until the next full step, before the solve counts
  /// as failed (at most three times a solve). Off by
  /// default: it removes the contact-edge halvings of bilateral roughness (coarse-bilateral
  /// 25 → 7), but the elastic pair's snap-throughs then land differently from one slip period
  /// to the next (test_sliding_periodic).
  bool edge_tangent = false;
  /// While dragging, also predict a step from the state one slip period back (stepping::
  /// Predictor::set_period), taken where it would have predicted the last state best. Off by
  /// default: the default scene's viscoelastic pair then needs 906 Newton iterations instead of
  /// 1141 (one per step once the response repeats), but elastic pairs' snap-throughs land
  /// differently from one period to the next (test_sliding_periodic: 1e-3 apart).
  bool periodic_predictor = false;
  /// A failed attempt whose predicted state carried less than half the load (the extrapolation
  /// lifted the slave) is retried once from the rigidly balanced state before the step is
  /// halved, as one that carried more than twice the load always is (problems/sliding.cpp).
  /// Off by default: `unilateral-elastic` then halves 13 times instead of 350, but the
  /// frictional elastic pair of test_sliding_periodic lands its snap-throughs alternately on
  /// two branches (its minimum k_m 0.25429 and 0.25574 in alternate slip periods).
  bool retry_lifted = false;
  /// Every retry of a failed attempt (above; with this key also one whose prediction carried
  /// the load) starts from the last accepted state, shifted rigidly until contact carries the
  /// step's load, instead of from the extrapolation so shifted (problems/sliding.cpp,
  /// SlidingTest::predict). `default-damage`'s ramp step 4 failed from both the
  /// extrapolation and its balanced shift: they touch at the two points beside the asperity's
  /// tip, with the tip open, and Newton's steps there were 2.5–13 µm long. From the last state
  /// (tip in stick) with edge_tangent that step passes at the nominal step. Off by default:
  /// the retry costs a second failed solve where the halving would follow anyway (the elastic
  /// pairs' onset of gross slip).
  bool retry_from_last = false;
  /// The line search's slip-reversal step (newton.cpp, line_search): a trial step along which a
  /// point that slipped one way slips the other way is tried first shortened to the fraction
  /// at which that point is in the middle of its stick range
  /// (NonlinearProblem::reversal_fraction): after a rejected trial instead of halving, and
  /// after an accepted full step that does not converge, taken there if it decreases ‖R‖. The
  /// residual is piecewise smooth with kinks where points change state; with the slip branch's
  /// tangent (no tangential stiffness) a full step from one slip direction overshoots the
  /// narrow stick range (2 k₀ p/ε_T wide) into the other, and the next one back. Off by
  /// default: the elastic pair of test_sliding_periodic then passes its snap-throughs
  /// differently from period to period (k_m's mean over a period 2.7e-4 apart), and
  /// coarse-bilateral halves 7 times instead of 4; the default scene and the other shipped
  /// sliding scenes set it (README Performance).
  bool reversal_step = false;
  /// The ramp's predictor (problems/sliding.cpp): where the linear extrapolation's contact
  /// force exceeds this multiple of the load (it presses points that are about to touch into
  /// the master), the extrapolation is shortened to carry at most that; 0 = off (default).
  /// Set with reversal_step: alone it gave the default scene's ramp 3 halvings.
  double ramp_force_limit = 0.0;
  /// The sliding model reports a state in which no contact point is active as not admissible
  /// (NonlinearProblem::admissible): the slave is held by contact alone, so its tangent there
  /// is singular, and the line search shortens such a trial instead of accepting it and
  /// failing the next linear solve (`unilateral-elastic`'s first step halved twice so). Off by
  /// default: `bilateral-elastic`'s snap-throughs then take another path, on which it stopped
  /// at t/T₀ = 3.77 (4 cutbacks and the stabilized step failed); set with reversal_step.
  bool reject_contact_free = false;
  /// The watchdog step (newton.cpp, line_search): where the full step is rejected, the Newton
  /// step from that trial point with its own tangent (already evaluated) is tried, and the
  /// point it reaches is taken if it halves ‖R‖ from the origin (two iterations); else the
  /// line search backtracks from the origin as without it. At the elastic pairs' onset of gross
  /// slip the full step slides the slave's contact face 0.1 µm along its own curved surface and
  /// presses it in by the surface's curvature (‖R‖ 0.03 → 3.7, quadratic in the step), which
  /// the next step from there undoes (‖R‖ 0.015): without it the line search crept for 25
  /// iterations and the step was halved. Off by default: test_sliding_periodic's elastic pair
  /// then passes its snap-throughs differently from period to period.
  bool watchdog = false;
};

/// \brief What a time-stepping loop does when Newton fails in a step (DESIGN.md §7): halve the
/// step up to `max_cutbacks` times in a row; at the smallest step try pseudo-transient
/// continuation (`continuation_iterations`, 0 = off) and, as the last resort, the stabilized
/// step R(u) + c (u − u_pred) = 0 with c/k from `stabilization` grown tenfold up to
/// `max_stabilization` (0 = off); see newton.hpp.
struct FallbackOptions {
  int max_cutbacks = 4;
  int continuation_iterations = 300;
  double stabilization = 1e-3;
  double max_stabilization = 1.0;
};

}  // namespace slipscale::solvers
