#pragma once
/// \file diagonal_matrix.hpp
/// \brief The tangent of the solver tests' decoupled systems: a diagonal CrsMatrix on a map,
/// and its diagonal set in place.

#include "assembly/tpetra_types.hpp"

namespace slipscale::testing {

/// \brief The identity on `map` (one entry per row, on the diagonal), fill complete.
inline Teuchos::RCP<CrsMatrix> diagonal_matrix(Teuchos::RCP<const Map> map) {
  auto K = Teuchos::rcp(new CrsMatrix(map, 1));
  for (size_t l = 0; l < map->getNodeNumElements(); ++l) {
    const GO g = map->getGlobalElement(l);
    const double one = 1.0;
    K->insertGlobalValues(g, 1, &one, &g);
  }
  K->fillComplete();
  return K;
}

/// \brief K_ii ← d(i) for every local row i of a diagonal_matrix.
template <class Diagonal>
void set_diagonal(CrsMatrix& K, size_t rows, const Diagonal& d) {
  K.resumeFill();
  for (size_t i = 0; i < rows; ++i) {
    const LO l = static_cast<LO>(i),
             col = K.getColMap()->getLocalElement(K.getRowMap()->getGlobalElement(l));
    const double value = d(i);
    K.replaceLocalValues(l, 1, &value, &col);
  }
  K.fillComplete();
}

}  // namespace slipscale::testing
