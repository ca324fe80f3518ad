#!/usr/bin/env bash
# Two (or more) builds of cylinderFoamDRL on copies of one case, in turn, so that their ratio comes
# from runs side by side in time (a shared machine's load moves absolute times by tens of percent).
#
#   bench/solverBuilds.sh [-r ROUNDS] [-s] CASE BIN_A BIN_B [BIN_C ...]
#
#   CASE   a case folder with its start time folder and controlDict's endTime set (e.g. a reference
#          case's run/ with `endTime: 11`: 2000 steps of the developed flow from t = 10)
#   BIN_*  folders holding cylinderFoamDRL (build/bin, or an install's bin/)
#   -r     rounds (default 3): each round runs every build once, in the order given
#   -s     SIGSTOP the machine's trainings (dfTrain, probeSweep, dfEval, pimpleFoam) during the runs,
#          SIGCONT after: they then neither slow the runs nor are lost
#
# Prints per run the user CPU seconds and the solver's ms per step, then per build the median user
# seconds and the median of the per-round ratios to BIN_A (below 1: faster than BIN_A), and whether
# the builds' postProcessing files (forces, probes) are identical.
set -euo pipefail
rounds=3
pause=0
while getopts "r:s" opt; do
  case $opt in
    r) rounds=$OPTARG ;;
    s) pause=1 ;;
    *) sed -n '2,17p' "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[[ $# -ge 3 ]] || { sed -n '2,17p' "$0"; exit 2; }
case=$(cd "$1" && pwd)
shift
bins=()
for b in "$@"; do
  [[ -x $b/cylinderFoamDRL ]] || { echo "solverBuilds: no cylinderFoamDRL in $b" >&2; exit 1; }
  bins+=("$(cd "$b" && pwd)")
done

work=$(mktemp -d /tmp/dfdrl-builds.XXXXXX)
pids=""
cleanup() {
  [[ -n $pids ]] && kill -CONT $pids 2> /dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
if [[ $pause == 1 ]]; then
  pids=$(pgrep -x "dfTrain|probeSweep|dfEval|pimpleFoam" || true)
  [[ -n $pids ]] && kill -STOP $pids
fi

declare -A user
for r in $(seq "$rounds"); do
  for i in "${!bins[@]}"; do
    run=$work/run
    rm -rf "$run" && cp -r "$case" "$run"
    (cd "$run" && /usr/bin/time -f "%U" -o "$work/time" "${bins[$i]}/cylinderFoamDRL" > log 2>&1) ||
      { echo "solverBuilds: ${bins[$i]} failed on $case:" >&2; tail -5 "$run/log" >&2; exit 1; }
    u=$(cat "$work/time")
    user[$r,$i]=$u
    printf '%-40s round %d: %6.2f s user, %s ms per step\n' "${bins[$i]}" "$r" "$u" \
      "$(sed -n 's/.*: \([0-9.]*\) ms per step.*/\1/p' "$run/log")"
    rm -rf "$work/forces$i"
    [[ -d $run/postProcessing ]] && cp -r "$run/postProcessing" "$work/forces$i" || mkdir -p "$work/forces$i"
  done
done

median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
echo
for i in "${!bins[@]}"; do
  m=$(for r in $(seq "$rounds"); do echo "${user[$r,$i]}"; done | median)
  ratio=$(for r in $(seq "$rounds"); do awk -v a="${user[$r,0]}" -v b="${user[$r,$i]}" 'BEGIN {print b / a}'; done | median)
  same=""
  if [[ $i -gt 0 ]]; then
    if diff -rq "$work/forces0" "$work/forces$i" > /dev/null; then same=", postProcessing identical"; else same=", postProcessing differs"; fi
  fi
  printf '%-40s median %6.2f s user, median ratio to the first %.3f%s\n' "${bins[$i]}" "$m" "$ratio" "$same"
done
