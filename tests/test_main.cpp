// GoogleTest main for every slipscale test: MPI and Kokkos through Tpetra's scope guard, one
// BLAS thread as in the program (util/blas_threads.hpp); only rank 0 prints.
#include <gtest/gtest.h>

#include <Tpetra_Core.hpp>

#include "util/blas_threads.hpp"

int main(int argc, char** argv) {
  Tpetra::ScopeGuard guard(&argc, &argv);
  slipscale::util::limit_blas_threads();
  ::testing::InitGoogleTest(&argc, argv);
  if (Tpetra::getDefaultComm()->getRank() != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  return RUN_ALL_TESTS();
}
