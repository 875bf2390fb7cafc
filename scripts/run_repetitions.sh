#!/usr/bin/env bash
# Runs N repetitions of each system with seeds 1..N, then the report of all: the study command
# (scripts/run_study.sh, which runs several at once and resumes) with the older arguments.
#   scripts/run_repetitions.sh N [CONFIG] [OUT_DIR] [SYSTEMS...]
# e.g. scripts/run_repetitions.sh 20 config/paper.yaml results/paper lamarckian darwinian fixed_body_lamarckian fixed_body_darwinian
# Default CONFIG config/paper.yaml, OUT_DIR results/repetitions, SYSTEMS lamarckian darwinian.
# A finished run's bag is skipped and an unfinished one resumed, so the script can be restarted
# after a crash; a failed run makes it exit non-zero.
set -euo pipefail
cd "$(dirname "$0")/.."
n="${1:?usage: run_repetitions.sh N [CONFIG] [OUT_DIR] [SYSTEMS...]}"
config="${2:-config/paper.yaml}"
out="${3:-results/repetitions}"
shift $(( $# < 3 ? $# : 3 ))
systems=("$@")
[ ${#systems[@]} -gt 0 ] || systems=(lamarckian darwinian)
exec scripts/run_study.sh "$config" "$out" --seeds "$n" --systems "$(IFS=,; echo "${systems[*]}")"
