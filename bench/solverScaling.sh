#!/usr/bin/env bash
# Cost per time step of cylinderFoamDRL against the cell count: every mesh preset of the Re100
# tutorial (coarse, gridI, gridII, gridIII, fine ≈ 4 × gridII), N steps from rest each, one core.
#
#   bench/solverScaling.sh [-n STEPS] [-r REPEATS] [-b BUILD_BIN]
#
# Prints cells, wall time per step and per cell-step (medians of REPEATS runs, default 3, the
# presets taken in turn), nnz of the pressure factor and the peak memory (max RSS).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
steps=400
repeats=3
bin=$here/build/bin
while getopts "n:r:b:" opt; do
  case $opt in
    n) steps=$OPTARG ;;
    r) repeats=$OPTARG ;;
    b) bin=$OPTARG ;;
    *) sed -n '2,10p' "$0"; exit 2 ;;
  esac
done
source "$here/bench/tutorialCase.sh"
work=$(mktemp -d /tmp/dfdrl-scaling.XXXXXX)
trap 'rm -rf "$work"' EXIT
endTime=$(awk -v n="$steps" 'BEGIN {printf "%.6g", n * 5e-4}')
presets="coarse gridI gridII gridIII fine"
for preset in $presets; do
  tutorialCase "$work/$preset" "$preset" "$endTime" 1000
done
for ((i = 1; i <= repeats; ++i)); do
  for preset in $presets; do
    c=$work/$preset
    rm -rf "$c"/postProcessing "$c"/[1-9]* "$c"/0.[0-9]*
    /usr/bin/time -f "%M" -o "$c/rss" "$bin/cylinderFoamDRL" -case "$c" > "$c/log.run"
    grep -oP 'steps in [0-9.]+ s: \K[0-9.]+(?= ms per step)' "$c/log.run" >> "$c/ms"
  done
done
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
printf '%-8s %8s %12s %16s %12s %12s\n' preset cells "ms/step" "us/cell-step" "nnz(L) p" "max RSS MB"
for preset in $presets; do
  c=$work/$preset
  cells=$(grep -oP 'Built \K[0-9]+' "$c/log.mesh")
  ms=$(median < "$c/ms")
  us=$(awk -v ms="$ms" -v n="$cells" 'BEGIN {printf "%.3f", 1000 * ms / n}')
  nnz=$(grep -oP 'p: cholmod \(.*?nnz\(L\) \K[0-9]+' "$c/log.run")
  printf '%-8s %8s %12s %16s %12s %12.1f\n' "$preset" "$cells" "$ms" "$us" "$nnz" "$(($(cat "$c/rss") / 1024))"
done
