#!/usr/bin/env bash
# The main job (make run): a small Lamarckian-vs-Darwinian experiment (config/quick.yaml),
# one run of each system through the real nodes, then the report of both bags.
# Bags and report go to results/quick/ ; a run whose bag is already there is resumed (a
# finished one ends at once), so an interrupted `make run` goes on where it stopped.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH=/usr/bin:/bin:$PATH
# Show the evolver's progress lines as they come, through the pipe to grep below.
export ROSCONSOLE_STDOUT_LINE_BUFFERED=1 PYTHONUNBUFFERED=1
source scripts/progress_display.sh
# This repository's devel space when it is the workspace; otherwise the caller's sourced
# workspace (the repository in the src/ of another one).
set +u
if [ -f devel/setup.bash ]; then
  source devel/setup.bash
fi
set -u
rospack find lamarck_evolution > /dev/null || { echo "no workspace with lamarck_evolution is sourced" >&2; exit 1; }
config="$PWD/config/quick.yaml"
out="$PWD/results/quick"
seed="${SEED:-1}"
mkdir -p "$out"
start=$(date +%s)
for mode in lamarckian darwinian; do
  bag="$out/${mode}_${seed}.bag"
  echo "=== $mode run (seed $seed, config $config) -> $bag"
  progress_display_start "/${mode}_${seed}/progress"  # the launch's namespace
  roslaunch --skip-log-check lamarck_evolution "$mode.launch" config:="$config" seed:="$seed" bag:="$bag" \
    2>&1 | progress_log_filter || true
  progress_display_stop
  if ! /usr/bin/python3 - "$bag" <<'PY'
import sys, yaml, rosbag
with rosbag.Bag(sys.argv[1]) as bag:
    info = next(m for _, m, _ in bag.read_messages(topics=["/lamarck/run_info"]))
    done = sum(1 for _ in bag.read_messages(topics=["/lamarck/generations"]))
want = yaml.safe_load(info.config_yaml)["evolution"]["generations"]
sys.exit(0 if done == want else 1)
PY
  then
    echo "the $mode run did not finish: see the log above; run 'make run' again to resume it" >&2
    exit 1
  fi
done
end=$(date +%s)
lamarck_evolution/scripts/report.py "$out/lamarckian_${seed}.bag" "$out/darwinian_${seed}.bag" --out "$out/report" --video
echo
echo "wall time of both runs: $((end - start)) s"
echo "bags:   $out/lamarckian_${seed}.bag $out/darwinian_${seed}.bag"
echo "report: $out/report/index.html"
echo "replay the fittest robot in rviz: roslaunch lamarck_evolution replay.launch bag:=$out/lamarckian_${seed}.bag"
echo
echo "One run of each system at the demo scale says nothing about the paper's findings: its"
echo "differences are within the spread between seeds. What a study of 20 seeds per system"
echo "resolves at pilot scale is in docs/study.md (\"The answer at this scale\"), its run"
echo "summaries in docs/study/; its findings table from them:"
echo "  rosrun lamarck_evolution report.py --summaries docs/study/pilot --out results/study_report"
