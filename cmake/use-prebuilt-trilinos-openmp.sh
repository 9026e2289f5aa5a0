#!/usr/bin/env bash
# Unpack the ready-made OpenMP Trilinos (../shared/prebuilt, DESIGN.md §3) at its baked-in
# prefix /opt/trilinos-omp. Prints the Trilinos_DIR to use. Exit 1 when the archive is absent.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
archive=${SLIPSCALE_PREBUILT:-$here/../shared/prebuilt/trilinos-13.2-openmp.tar.xz}
dir=/opt/trilinos-omp/lib/cmake/Trilinos
if [ ! -f "$dir/TrilinosConfig.cmake" ]; then
  [ -f "$archive" ] || { echo "use-prebuilt-trilinos-openmp: no $archive" >&2; exit 1; }
  echo "7d61067989549bff444d5a94b26aeebcd602b8081f3c5cd3cbe68f5ed7144d3e  $archive" | sha256sum -c --quiet
  tar -xJf "$archive" -C /
fi
echo "$dir"
