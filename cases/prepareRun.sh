#!/usr/bin/env bash
# Shared first half of the reference cases' Allrun: makes CASE/run/ from a tutorial
# (tutorials/cylinder2D/Re100 unless named) with CASE/overrides/ on top, meshes it and runs the
# uncontrolled flow to t = 10, the developed state that training episodes start from. Finished
# steps are skipped; overrides/ is copied again every time.
#
#   cases/prepareRun.sh CASE [TUTORIAL]   # e.g. Re500; binaries from $DFDRL_BIN (default: build/bin)
#   cases/prepareRun.sh -dictionariesOnly CASE [TUTORIAL]   # only run/'s dictionaries (a test checks the
#                                                            # committed results against them)
set -euo pipefail
dictionariesOnly=false
if [[ ${1:-} == -dictionariesOnly ]]; then
  dictionariesOnly=true
  shift
fi
caseDir=$(cd "$1" && pwd)
tutorial=${2:-Re100}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$caseDir"
if [[ ! -d run ]]; then
  cp -r "$root/tutorials/cylinder2D/$tutorial" run
  run/Allclean > /dev/null
fi
# The case's own settings, every time: an edit of overrides/ (e.g. more repeats) takes effect in run/.
if [[ -d overrides ]]; then cp -r overrides/. run/; fi
sed -i 's/^endTime: .*/endTime: 10          # the stored developed state episodes start from/' run/system/controlDict
$dictionariesOnly && exit 0
export DFDRL_BIN=${DFDRL_BIN:-$root/build/bin}
. "$DFDRL_BIN/RunFunctions"
cd run
meshOnce > /dev/null
[[ -d 10 ]] || runApplication cylinderFoamDRL > /dev/null
