#!/usr/bin/env bash
# One probeSweep entry per SLURM array task. Submit from a node that sees the case:
#
#   n=$(probeSweep -case CASE -list -noBanner | wc -l)
#   sbatch --array=1-$n etc/slurm/probeSweep.sbatch CASE
#   ...                                   # when all tasks have ended:
#   probeSweep -case CASE -collect && dfPlot sweep -case CASE
#
# Each task trains and evaluates entry number $SLURM_ARRAY_TASK_ID (as -list numbers them) in the
# shared CASE: entries write only their own CASE/sweep/<entry>/, and a finished one is skipped, so
# resubmitting the array reruns only what is missing (an interrupted entry resumes from its
# checkpoint). The case must have been prepared (mesh and stored uncontrolled state) beforehand.
# Set the cores to the sweep's `environments` (threads per training); edit the limits for your site.
#SBATCH --job-name=probeSweep
#SBATCH --cpus-per-task=1
#SBATCH --time=12:00:00
#SBATCH --output=probeSweep-%A_%a.log
set -euo pipefail
case=${1:?usage: sbatch --array=1-N probeSweep.sbatch CASE}
: "${SLURM_ARRAY_TASK_ID:?run this through sbatch --array}"
# the project's environment (etc/bashrc of an installed or built dfdrl) puts probeSweep on PATH
command -v probeSweep > /dev/null || { echo "probeSweep is not on PATH: source dfdrl's etc/bashrc" >&2; exit 1; }
exec probeSweep -case "$case" -entry "$SLURM_ARRAY_TASK_ID"
