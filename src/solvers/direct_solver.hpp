#pragma once
/// \file direct_solver.hpp
/// \brief Direct solvers of a whole matrix held by one rank (a serial communicator; several
/// ranks gather to rank 0 first, linear_solver.cpp): KLU2 through Amesos2, or a banded LU
/// (LAPACK dgbtrf/dgbtrs through Teuchos::LAPACK) of the matrix reordered to the narrowest band
/// of the natural ordering, reverse Cuthill–McKee (Boost Graph; and from a whole far level) and
/// the problem's own candidate (set_ordering_candidate).

#include <memory>
#include <string>
#include <vector>

#include "assembly/tpetra_types.hpp"

namespace slipscale::solvers {

class DirectSolver {
 public:
  /// \brief "KLU2" or "LAPACK" (banded LU).
  static std::unique_ptr<DirectSolver> create(const std::string& type);
  virtual ~DirectSolver() = default;
  /// \brief Factor M's current values. The first call fixes the sparsity pattern (KLU2's
  /// symbolic factorization, the band ordering); later matrices must have the same pattern.
  /// Throws std::runtime_error, naming the pivot, when the matrix is singular.
  virtual void factor(const Teuchos::RCP<CrsMatrix>& M) = 0;
  /// \brief X = M⁻¹ B with the factors (B, X on M's row map).
  virtual void solve(const MultiVector& B, MultiVector& X) = 0;
  /// \brief A further ordering (new index → old) for the banded LU to weigh against the
  /// natural one and RCM before its first factorization (ignored by KLU2 and if not a
  /// permutation of the matrix's rows): the problem's own, where it knows a narrower band.
  virtual void set_ordering_candidate(std::vector<int> order) { (void)order; }
  /// \brief For reports: the band's half widths (LAPACK), 0 otherwise.
  virtual int lower_bandwidth() const { return 0; }
  virtual int upper_bandwidth() const { return 0; }
};

}  // namespace slipscale::solvers
