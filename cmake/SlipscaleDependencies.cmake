# Dependency discovery. Everything is wrapped in INTERFACE targets:
#   slipscale::trilinos  Kokkos, Teuchos, Sacado, Tpetra, Belos, MueLu, Amesos2, Ifpack2
#   slipscale::deps      MPI, METIS, parallel HDF5, yaml-cpp

set(SLIPSCALE_TRILINOS_COMPONENTS
    Kokkos KokkosKernels Teuchos Sacado Tpetra Xpetra Belos Ifpack2 Amesos2 MueLu)
if(NOT Trilinos_DIR AND EXISTS /usr/lib/x86_64-linux-gnu/cmake/Trilinos)
  set(Trilinos_DIR /usr/lib/x86_64-linux-gnu/cmake/Trilinos CACHE PATH "Trilinos CMake config")
endif()
find_package(Trilinos 13.2 REQUIRED COMPONENTS ${SLIPSCALE_TRILINOS_COMPONENTS})
message(STATUS "slipscale: Trilinos ${Trilinos_VERSION} from ${Trilinos_DIR}")

# Which Kokkos backends this Trilinos carries (read off its KokkosCore_config.h).
find_file(SLIPSCALE_KOKKOS_CONFIG KokkosCore_config.h PATHS ${Trilinos_INCLUDE_DIRS} NO_DEFAULT_PATH)
file(STRINGS ${SLIPSCALE_KOKKOS_CONFIG} _kokkos_openmp REGEX "^#define KOKKOS_ENABLE_OPENMP")
unset(SLIPSCALE_KOKKOS_CONFIG CACHE)
set(SLIPSCALE_KOKKOS_OPENMP OFF)
if(_kokkos_openmp)
  set(SLIPSCALE_KOKKOS_OPENMP ON)
endif()
message(STATUS "slipscale: Kokkos OpenMP backend: ${SLIPSCALE_KOKKOS_OPENMP}")

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(OpenMP)

add_library(slipscale_trilinos INTERFACE)
add_library(slipscale::trilinos ALIAS slipscale_trilinos)
target_include_directories(slipscale_trilinos SYSTEM INTERFACE
                           ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS})
target_link_libraries(slipscale_trilinos INTERFACE ${Trilinos_LIBRARIES}
                      ${Trilinos_TPL_LIBRARIES} MPI::MPI_CXX)
if(SLIPSCALE_KOKKOS_OPENMP)
  # Kokkos refuses to compile without -fopenmp when its OpenMP backend is on.
  target_link_libraries(slipscale_trilinos INTERFACE OpenMP::OpenMP_CXX)
endif()

# METIS (Debian: libmetis-dev, no CMake config).
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)

# Parallel HDF5 (Debian: libhdf5-openmpi-dev).
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(WARNING "slipscale: HDF5 at ${HDF5_INCLUDE_DIRS} is not the parallel build")
endif()

find_package(yaml-cpp REQUIRED)

# Boost Graph (header-only): the reverse Cuthill–McKee ordering of the banded LU.
find_package(Boost 1.74 REQUIRED)

add_library(slipscale_deps INTERFACE)
add_library(slipscale::deps ALIAS slipscale_deps)
target_include_directories(slipscale_deps SYSTEM INTERFACE ${METIS_INCLUDE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(slipscale_deps INTERFACE ${METIS_LIBRARY} ${HDF5_C_LIBRARIES} yaml-cpp
                      Boost::headers MPI::MPI_CXX)

# Python with numpy/matplotlib for plots (Debian's interpreter, not a pyenv one).
find_package(Python3 COMPONENTS Interpreter)
