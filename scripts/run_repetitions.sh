#!/usr/bin/env bash
# Runs N repetitions of each system with seeds 1..N, one after another, then the report of all.
#   scripts/run_repetitions.sh N [CONFIG] [OUT_DIR] [SYSTEMS...]
# e.g. scripts/run_repetitions.sh 20 config/paper.yaml results/paper lamarckian darwinian fixed_body_lamarckian fixed_body_darwinian
# A run whose bag exists is resumed, so the script can be restarted after a crash.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH=/usr/bin:/bin:$PATH
# Show the evolver's progress lines as they come, through the pipe to grep below.
export ROSCONSOLE_STDOUT_LINE_BUFFERED=1 PYTHONUNBUFFERED=1
source scripts/progress_display.sh
n="${1:?usage: run_repetitions.sh N [CONFIG] [OUT_DIR] [SYSTEMS...]}"
config="$(realpath "${2:-config/paper.yaml}")"
out="$(realpath -m "${3:-results/repetitions}")"
shift $(( $# < 3 ? $# : 3 ))
systems=("$@")
[ ${#systems[@]} -gt 0 ] || systems=(lamarckian darwinian)
# This repository's devel space when it is the workspace; otherwise the caller's sourced
# workspace (the repository in the src/ of another one).
set +u
if [ -f devel/setup.bash ]; then
  source devel/setup.bash
fi
set -u
rospack find lamarck_evolution > /dev/null || { echo "no workspace with lamarck_evolution is sourced" >&2; exit 1; }
mkdir -p "$out"
bags=()
for seed in $(seq 1 "$n"); do
  for mode in "${systems[@]}"; do
    bag="$out/${mode}_${seed}.bag"
    echo "=== $mode seed $seed -> $bag"
    progress_display_start "/${mode}_${seed}/progress"  # the launch's namespace
    roslaunch --skip-log-check lamarck_evolution "$mode.launch" config:="$config" seed:="$seed" bag:="$bag" \
      2>&1 | progress_log_filter || true
    progress_display_stop
    bags+=("$bag")
  done
done
lamarck_evolution/scripts/report.py "${bags[@]}" --out "$out/report"
echo "report: $out/report/index.html"
