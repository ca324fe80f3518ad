#!/usr/bin/env bash
# Cost per time step of cylinderFoamDRL against the cell count: every mesh preset of the Re100
# tutorial (coarse, gridI, gridII, gridIII, fine ≈ 4 × gridII), N steps from rest each, one core.
#
#   bench/solverScaling.sh [-n STEPS] [-b BUILD_BIN]
#
# Prints cells, wall time per step, time per cell-step, nnz of the pressure factor and the
# peak memory (max RSS) of each run.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
steps=400
bin=$here/build/bin
while getopts "n:b:" opt; do
  case $opt in
    n) steps=$OPTARG ;;
    b) bin=$OPTARG ;;
    *) sed -n '2,9p' "$0"; exit 2 ;;
  esac
done
source "$here/bench/tutorialCase.sh"
work=$(mktemp -d /tmp/dfdrl-scaling.XXXXXX)
trap 'rm -rf "$work"' EXIT
endTime=$(awk -v n="$steps" 'BEGIN {printf "%.6g", n * 5e-4}')
printf '%-8s %8s %12s %16s %12s %12s\n' preset cells "ms/step" "us/cell-step" "nnz(L) p" "max RSS MB"
for preset in coarse gridI gridII gridIII fine; do
  c=$work/$preset
  tutorialCase "$c" "$preset" "$endTime" 1000
  /usr/bin/time -f "%M" -o "$c/rss" "$bin/cylinderFoamDRL" -case "$c" > "$c/log.run"
  cells=$(grep -oP 'Built \K[0-9]+' "$c/log.mesh")
  ms=$(grep -oP 'steps in [0-9.]+ s: \K[0-9.]+(?= ms per step)' "$c/log.run")
  us=$(grep -oP '\(\K[0-9.]+(?= us per cell-step)' "$c/log.run")
  nnz=$(grep -oP 'p: cholmod \(.*nnz\(L\) \K[0-9]+' "$c/log.run")
  printf '%-8s %8s %12s %16s %12s %12.1f\n' "$preset" "$cells" "$ms" "$us" "$nnz" "$(($(cat "$c/rss") / 1024))"
done
