#!/usr/bin/env bash
# Build (if needed) and run every test with ctest (labels unit, mpi, regression).
# BUILD_DIR and TRILINOS_DIR select another build, e.g. the OpenMP one:
#   BUILD_DIR=build-omp TRILINOS_DIR=/opt/trilinos-omp/lib/cmake/Trilinos OMP_NUM_THREADS=2 \
#     bash cmake/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build}
args=(-S . -B "$build" -DCMAKE_BUILD_TYPE=Release)
[ -n "${TRILINOS_DIR:-}" ] && args+=(-DTrilinos_DIR="$TRILINOS_DIR")
cmake "${args[@]}"
cmake --build "$build" -j"$(nproc)"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$build" && ctest --output-on-failure -j"$(nproc)" "$@"
