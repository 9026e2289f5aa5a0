#pragma once
/// \file blas_threads.hpp
/// \brief One BLAS thread for the whole program, unless the user asks for more.
///
/// Debian's default BLAS and LAPACK are OpenBLAS's pthread build, which starts one thread per
/// core when the library loads. Our LAPACK calls are small banded LU factorizations and solves
/// (780 dofs, bandwidth about 200: about a millisecond each), far below the size at which
/// OpenBLAS's threads pay; on this machine's 2 vCPUs waking them made each factorization of the
/// default scene 46 ms instead of 1.4 ms and the scene 72 s instead of 11 s, most of it system
/// time, and in the OpenMP build they compete with Kokkos's threads. The threads are set when
/// the library loads, from OPENBLAS_NUM_THREADS, so the program sets them afterwards through
/// OpenBLAS's own openblas_set_num_threads, looked up at run time: nothing is linked to
/// OpenBLAS itself, and with another BLAS this does nothing.

namespace slipscale::util {

/// \brief What limit_blas_threads did.
struct BlasThreads {
  bool openblas = false;  ///< OpenBLAS is the BLAS the program runs with
  bool user_set = false;  ///< OPENBLAS_NUM_THREADS was set, and left to OpenBLAS
  int threads = -1;       ///< OpenBLAS's thread count afterwards (−1: not OpenBLAS)
};

/// \brief Set OpenBLAS to one thread, unless OPENBLAS_NUM_THREADS is set (then it is the user's
/// choice and stays); call before the first BLAS or LAPACK call (MPI ranks each do).
BlasThreads limit_blas_threads();

}  // namespace slipscale::util
