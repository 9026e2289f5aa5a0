#pragma once
/// \file enforcement.hpp
/// \brief One step's contact enforcement (DESIGN.md §1.5, §7): Newton at fixed multipliers,
/// then the augmented-Lagrangian (Uzawa) update, until the constraint violation is below
/// contact.tolerance (penalty: one solve), with penalty growth on stagnation and, at the
/// smallest step, Newton's fallbacks (pseudo-transient continuation, stabilized step).

#include <string>
#include <vector>

#include "assembly/mechanics_problem.hpp"
#include "contact/mortar_contact.hpp"
#include "solvers/newton.hpp"

namespace slipscale::contact {

/// \brief The solver settings of a step and where in the step controller it stands.
struct EnforcementSettings {
  solvers::NewtonOptions newton;
  solvers::FallbackOptions fallbacks;
  bool last_level = false;                         ///< smallest step: the fallbacks may be tried
  bool previous_stabilized = false;                ///< the last accepted step was stabilized
  double reference_scale = 0.0;                    ///< Newton's relative tolerance refers to it
  solvers::NewtonMemory* newton_memory = nullptr;  ///< carried from step to step (newton.hpp)
};

/// \brief What the enforcement did; `failure` is empty when the step converged.
struct EnforcementResult {
  std::string failure;
  int newton_its = 0, linear_its = 0, augmentations = 0;
  double violation = 0.0;
  double penalty_factor = 1.0;
  double stabilization = 0.0;                       ///< factor of the stabilization used (0: none)
  double stabilization_stiffness = 0.0;             ///< its c
  std::vector<std::vector<double>> residual_norms;  ///< per Newton solve
  bool converged() const { return failure.empty(); }
};

/// \brief Solve the step from the initial guess u (prescribed values applied): Newton at fixed
/// multipliers, augment, repeat (at most contact.max_augmentations). Method of multipliers
/// with penalty growth (Bertsekas 1982, §2.2; Nocedal & Wright 2006, Alg. 17.4): an update that
/// does not reduce the violation fourfold — typically a point cycling between stick and slip or
/// in and out of contact, whose cycle the multiplier update alone does not close — multiplies
/// ε_N and ε_T by contact.penalty_growth (at most max_penalty_factor in the step); the cycle's
/// amplitude in length shrinks with 1/ε while the accepted state meets the same tolerance.
/// u_pred is the step's predictor (the stabilization's reference state). The penalty factor is
/// 1 again on return; the multipliers are those of the last update (the caller restores them
/// when the step failed).
EnforcementResult enforce_contact(MortarContact& contact, assembly::MechanicsProblem& prob,
                                  solvers::LinearSolver& linear, Vector& u, const Vector& u_pred,
                                  const EnforcementSettings& settings);

}  // namespace slipscale::contact
