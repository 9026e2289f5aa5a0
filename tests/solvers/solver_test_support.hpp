#pragma once
/// \file solver_test_support.hpp
/// \brief What the solver tests share besides the diagonal tangent (diagonal_matrix.hpp): the
/// direct solver they solve with, and a maximum over the ranks.

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_ParameterList.hpp>

#include "assembly/tpetra_types.hpp"

namespace slipscale::testing {

/// \brief The LinearSolver parameters of the solver tests: KLU2 (any rank count).
inline Teuchos::ParameterList klu2_parameters() {
  Teuchos::ParameterList p;
  p.set("type", "KLU2");
  return p;
}

/// \brief The largest of each rank's `local` over the ranks of `map`.
inline double max_over_ranks(const Map& map, double local) {
  double global = local;
  Teuchos::reduceAll(*map.getComm(), Teuchos::REDUCE_MAX, 1, &local, &global);
  return global;
}

}  // namespace slipscale::testing
