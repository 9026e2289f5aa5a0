#!/usr/bin/env bash
# The main job, from a fresh Debian 12 machine: install the packages, build, run the most
# complete scene that exists (drivers/scenes/default.yaml), print and plot its results (a rerun
# replaces the earlier results/default: --force).
set -euo pipefail
cd "$(dirname "$0")/.."
bash cmake/install-debian-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
./build/drivers/slipscale run drivers/scenes/default.yaml --force "$@"
