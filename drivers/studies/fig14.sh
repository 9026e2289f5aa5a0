#!/usr/bin/env bash
# The paper's Fig. 14: γ̄⁽²⁾ and its interface/bulk split against t̄_N and θ_g for one random
# sample at θ̄ = θ₀ + 25 (fig14.yaml, 9 cases), drawn into results/fig14/fig14.png.
# usage: bash drivers/studies/fig14.sh [RANKS] [--set key=value ...]   (default 2 ranks)
set -uo pipefail
source "$(dirname "$0")/env.sh"
ranks=${1:-2}
shift || true
mpiexec -n "$ranks" --oversubscribe "$bin" sweep drivers/studies/fig14.yaml --out results/fig14 "$@"
status=$?
"$py" drivers/studies/plot_fig14.py results/fig14 && echo "figure: results/fig14/fig14.png"
exit $status
