#pragma once
/// \file linear_solver.hpp
/// \brief Linear solvers created by name from a Teuchos::ParameterList: Amesos2 (KLU2) or Belos
/// (CG, GMRES) preconditioned by MueLu smoothed aggregation.

#include <Teuchos_ParameterList.hpp>
#include <memory>
#include <string>

#include "assembly/tpetra_types.hpp"

namespace slipscale::solvers {

/// \brief Outcome of one linear solve.
struct LinearSolveResult {
  bool converged = false;
  int iterations = 0;              ///< Krylov iterations (0 for a direct solve)
  double relative_residual = 0.0;  ///< ‖b − Ax‖ / ‖b‖ actually achieved
  std::string message;             ///< reason when not converged
};

/// \brief A linear solver for a fixed sparsity pattern, refactored/re-preconditioned per matrix.
///
/// Parameters (all optional):
///   "type": "KLU2" (Amesos2, default) or "Belos"
///   "Belos": {"method": "CG" | "GMRES", solver parameters passed verbatim to Belos}
///   "MueLu": parameters passed verbatim to MueLu (the number of equations is set to `block`)
///   "reuse preconditioner": bool — MueLu::ReuseTpetraPreconditioner across set_matrix calls
/// Near-nullspace (translations, rotation) and coordinates go to MueLu when supplied.
class LinearSolver {
 public:
  explicit LinearSolver(const Teuchos::ParameterList& params);
  ~LinearSolver();

  /// \brief Rigid-body modes (columns) and nodal coordinates for MueLu; `block` dofs per node.
  void set_near_nullspace(Teuchos::RCP<MultiVector> nullspace, Teuchos::RCP<MultiVector> coords,
                          int block);
  /// \brief An ordering of the global rows (new → old) that the banded LU weighs against its
  /// own (DirectSolver::set_ordering_candidate); set before the first set_matrix.
  void set_band_ordering(std::vector<int> order);
  /// \brief Factor or build the preconditioner for A (same pattern every call).
  void set_matrix(Teuchos::RCP<CrsMatrix> A);
  /// \brief Solve A x = b; x is the initial guess on entry (Belos). `tolerance` > 0: the
  /// relative residual ‖b − A x‖/‖b‖ that suffices for this solve (an inexact Newton step); it
  /// applies where the solve is iterative on the factors of an earlier matrix ("reuse
  /// factorization"), which otherwise iterates to 1e-12 (a direct solve is exact anyway; Belos
  /// keeps its own "Convergence Tolerance").
  LinearSolveResult solve(const Vector& b, Vector& x, double tolerance = 0.0);
  /// \brief What carries from one matrix to the next, for a checkpoint: with "reuse
  /// factorization" (KLU2, one rank) the values of the matrix whose factors are reused and
  /// whether the next matrix is to be factored; empty otherwise. After restore_state the next
  /// set_matrix factors the saved values first, so a restarted run reuses the same factors.
  /// (MueLu's "reuse preconditioner" keeps a hierarchy that is not saved: a restart rebuilds it.)
  std::vector<double> save_state() const;
  void restore_state(const std::vector<double>& state);
  const std::string& type() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slipscale::solvers
