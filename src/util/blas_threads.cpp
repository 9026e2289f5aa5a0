#include "util/blas_threads.hpp"

#include <dlfcn.h>

#include <cstdlib>

namespace slipscale::util {

BlasThreads limit_blas_threads() {
  using SetThreads = void (*)(int);
  using GetThreads = int (*)();
  // The BLAS and LAPACK libraries are loaded with the program: their symbols are in the
  // global scope.
  auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  auto get = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  BlasThreads out;
  out.openblas = set != nullptr && get != nullptr;
  out.user_set = std::getenv("OPENBLAS_NUM_THREADS") != nullptr;
  if (!out.openblas) return out;
  if (!out.user_set) set(1);
  out.threads = get();
  return out;
}

}  // namespace slipscale::util
