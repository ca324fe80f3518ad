#!/usr/bin/env bash
# Training throughput of dfTrain on the paper's plant: actions (environment steps) per second,
# flow time steps per second, SAC updates per second, and the share of wall time spent in the
# flows (CFD, side by side) and in the agent (acting, lifting, learning).
#
#   bench/trainingThroughput.sh [-g PRESET] [-e "1 2"] [-n EPISODES] [-b BUILD_BIN]
#
#   -g  mesh preset (default gridII, the paper's training grid)
#   -e  numbers of environments side by side to measure (default "1 2")
#   -n  episodes per measurement (default 8 of 100 actions; the agent learns once its buffer
#       holds a batch of 512, i.e. from the 513th action on)
#
# The flow is developed uncontrolled to t = 4 once; each measurement then trains the paper's
# agent (512 x 512 networks, batch 512) from scratch. Prints one table row per measurement.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
preset=gridII
envs="1 2"
episodes=8
bin=$here/build/bin
while getopts "g:e:n:b:" opt; do
  case $opt in
    g) preset=$OPTARG ;;
    e) envs=$OPTARG ;;
    n) episodes=$OPTARG ;;
    b) bin=$OPTARG ;;
    *) sed -n '2,14p' "$0"; exit 2 ;;
  esac
done

work=$(mktemp -d /tmp/dfdrl-throughput.XXXXXX)
trap 'rm -rf "$work"' EXIT
base=$work/developed
source "$here/bench/tutorialCase.sh"
tutorialCase "$base" "$preset" 4 4
"$bin/cylinderFoamDRL" -case "$base" > "$work/log.developed"

printf "%-8s %-12s %-12s %-14s %-12s %-10s %-10s\n" cells environments actions/s "flow steps/s" updates/s "flow %" "agent %"
cells=$(grep -m1 "^mesh" "$work/log.developed" | awk '{print $3}')
for n in $envs; do
  dir=$work/train$n
  cp -r "$base" "$dir"
  cat > "$dir/constant/agentProperties" <<AGENT
sac:
  warmupSteps: 0
training:
  episodes: $episodes
  environments: $n
  checkpointInterval: 1000
AGENT
  "$bin/dfTrain" -case "$dir" > "$work/log.train$n"
  line=$(grep "^throughput" "$work/log.train$n")
  read -r actions steps updates flow agent < <(echo "$line" | sed -E 's/throughput: ([0-9.]+) actions\/s \(([0-9.]+) flow steps\/s\), ([0-9.]+) SAC updates\/s; wall time in the flows ([0-9.]+) %, in the agent ([0-9.]+) %/\1 \2 \3 \4 \5/')
  printf "%-8s %-12s %-12s %-14s %-12s %-10s %-10s\n" "$cells" "$n" "$actions" "$steps" "$updates" "$flow" "$agent"
done
