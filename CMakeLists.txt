# slipscale: thermomechanical homogenization of soft rough sliding interfaces
# (Temizer 2016, JMPS). See README.md and ../shared/DESIGN.md.
cmake_minimum_required(VERSION 3.20)
project(slipscale VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SLIPSCALE_ENABLE_TESTS "Build the GoogleTest suite" ON)
option(SLIPSCALE_ENABLE_PERF "Build the perf/ benchmarks" ON)
option(SLIPSCALE_USE_CCACHE "Use ccache when it is installed" ON)
option(SLIPSCALE_NATIVE_ARCH "Compile for the building machine's CPU (-march=native)" ON)
# Trilinos_DIR selects the Trilinos install (Debian's by default, or the OpenMP
# one of DESIGN.md §3: -DTrilinos_DIR=/opt/trilinos-omp/lib/cmake/Trilinos).

if(SLIPSCALE_USE_CCACHE)
  find_program(CCACHE_PROGRAM ccache)
  if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  endif()
endif()

if(SLIPSCALE_NATIVE_ARCH)
  add_compile_options(-march=native)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(SlipscaleDependencies)

add_subdirectory(src)
add_subdirectory(drivers)
if(SLIPSCALE_ENABLE_TESTS)
  enable_testing()
  include(SlipscaleTestHarness)
  add_subdirectory(tests)
endif()
if(SLIPSCALE_ENABLE_PERF)
  add_subdirectory(perf)
endif()
