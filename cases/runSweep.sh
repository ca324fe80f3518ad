#!/usr/bin/env bash
# The Allrun of a reference case that is a probeSweep (docs/training.md): its run/ from a tutorial and
# the case's overrides/ with the uncontrolled flow to t = 10 (prepareRun.sh), the entries committed in
# results/ copied in (and skipped), the sweep's other entries run (or the one -entry names), those
# finished now copied to results/ to be committed (sweepResults.sh), then the summary and the plots.
#
#   cases/runSweep.sh CASE [TUTORIAL] [-entry NAME|K]   # TUTORIAL: Re100 (default), Re500, Re1000
#   cases/runSweep.sh CASE [TUTORIAL] -list             # the entries and where they stand
set -euo pipefail
caseDir=$(cd "$1" && pwd)
shift
tutorial=Re100
if [[ $# -gt 0 && $1 != -* ]]; then
  tutorial=$1
  shift
fi
here=$(cd "$(dirname "$0")" && pwd)
"$here/prepareRun.sh" "$caseDir" "$tutorial"
export DFDRL_BIN=${DFDRL_BIN:-$(cd "$here/../build/bin" && pwd)}
. "$DFDRL_BIN/RunFunctions"
"$here/sweepResults.sh" restore "$caseDir"
cd "$caseDir/run"
if [[ ${1:-} == -list ]]; then
  "$DFDRL_BIN/probeSweep" -list -noBanner
  exit 0
fi
runApplication probeSweep "$@"
"$here/sweepResults.sh" keep "$caseDir"
runApplication probeSweep -collect
runApplication dfPlot all
