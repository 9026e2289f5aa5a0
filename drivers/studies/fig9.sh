#!/usr/bin/env bash
# The paper's Fig. 9: the non-dissipative heating terms H_e, H_v (5.14) of both bodies against
# time in the default scene, from one run's series.csv: results/fig9/fig9.png.
# usage: bash drivers/studies/fig9.sh [--set key=value ...]   (the paper's full time line by
# default: 10 T₀ of dragging, ~2 min here)
set -euo pipefail
source "$(dirname "$0")/env.sh"
"$bin" run drivers/scenes/default.yaml --force --out results/fig9 "$@"
"$py" drivers/studies/plot_fig9.py results/fig9 && echo "figure: results/fig9/fig9.png"
