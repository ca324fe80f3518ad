#!/usr/bin/env bash
# The committed results of a probeSweep study, CASE/results/<entry>/, and its run, CASE/run/sweep/:
#
#   cases/sweepResults.sh restore CASE   # copies the committed entries into run/sweep/<entry>/results/,
#                                        # so that probeSweep skips them and runs only the missing ones
#   cases/sweepResults.sh keep CASE      # copies the run's finished entries to CASE/results/<entry>/
#                                        # (all but the policy, 1.4 MB each: it stays in run/)
#
# An entry's results folder is described in docs/training.md (probeSweep).
set -euo pipefail
action=${1:?usage: sweepResults.sh restore|keep CASE}
caseDir=$(cd "${2:?usage: sweepResults.sh restore|keep CASE}" && pwd)
case $action in
restore)
  for kept in "$caseDir"/results/*/; do
    [[ -f $kept/result.dat ]] || continue
    entry=$(basename "$kept")
    target=$caseDir/run/sweep/$entry/results
    [[ -e $target ]] && continue
    mkdir -p "$(dirname "$target")"
    cp -r "$kept" "$target"
    echo "sweepResults: $entry from results/ (finished before)"
  done
  ;;
keep)
  for finished in "$caseDir"/run/sweep/*/results/; do
    [[ -f $finished/result.dat ]] || continue
    entry=$(basename "$(dirname "$finished")")
    target=$caseDir/results/$entry
    [[ -e $target ]] && continue
    mkdir -p "$target"
    (cd "$finished" && find . -type f ! -name policy -exec cp --parents {} "$target/" \;)
    echo "sweepResults: $entry kept in results/"
  done
  ;;
*)
  echo "usage: sweepResults.sh restore|keep CASE" >&2
  exit 2
  ;;
esac
