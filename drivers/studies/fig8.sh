#!/usr/bin/env bash
# The paper's Fig. 8: k̄_m, ϑ̄_c and γ̄⁽²⁾ against t̄_N, v̄_T and θ̄⁽²⁾ around the default scene —
# three sweeps (fig8-pressure, fig8-velocity, fig8-temperature) and one figure, results/fig8.png.
# usage: bash drivers/studies/fig8.sh [RANKS] [--set key=value ...]   (default 2 ranks; the
# --set go to every case; a rerun resumes, skipping finished cases)
set -uo pipefail
source "$(dirname "$0")/env.sh"
ranks=${1:-2}
shift || true
status=0
for axis in pressure velocity temperature; do
  # A failed case is in its study's table and the plot leaves it out: go on, report at the end.
  mpiexec -n "$ranks" --oversubscribe "$bin" sweep "drivers/studies/fig8-$axis.yaml" \
    --out "results/fig8-$axis" "$@" || status=1
done
"$py" drivers/studies/plot_fig8.py results && echo "figure: results/fig8.png"
exit $status
