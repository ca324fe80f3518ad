#!/usr/bin/env bash
# The job array of probeSweep.sbatch without a scheduler: share a sweep among M workstations.
#
#   etc/slurm/probeSweepHosts.sh CASE K M     # on machine K of M (K = 1 … M), each on its own copy of CASE
#
# Runs entries K, K + M, K + 2M, … (as `probeSweep -list` numbers them) one after another, skipping
# finished ones. Afterwards copy every machine's CASE/sweep/<entry>/results/ into one case's
# sweep/<entry>/results/ and run `probeSweep -case CASE -collect` there. Example for two machines:
#
#   a$ etc/slurm/probeSweepHosts.sh run 1 2
#   b$ etc/slurm/probeSweepHosts.sh run 2 2
#   a$ rsync -a b:run/sweep/ run/sweep/ --include='*/' --include='results/***' --exclude='*'
#   a$ probeSweep -case run -collect
set -euo pipefail
case=${1:?usage: probeSweepHosts.sh CASE K M}
k=${2:?usage: probeSweepHosts.sh CASE K M}
m=${3:?usage: probeSweepHosts.sh CASE K M}
[[ $k =~ ^[0-9]+$ && $m =~ ^[0-9]+$ && $k -ge 1 && $k -le $m ]] || { echo "K must be 1 … M, M a number" >&2; exit 2; }
command -v probeSweep > /dev/null || { echo "probeSweep is not on PATH: source dfdrl's etc/bashrc" >&2; exit 1; }
n=$(probeSweep -case "$case" -list -noBanner | wc -l)
for ((i = k; i <= n; i += m)); do
  probeSweep -case "$case" -entry "$i"
done
