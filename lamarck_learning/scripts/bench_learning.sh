#!/usr/bin/env bash
# bench_learning.sh [ROBOT.yaml]
#
# Wall time of one lifetime learning (RevDE, every iteration of the configuration: 280
# evaluations with the paper's 10 iterations) with 1 and with 2 simulation threads, side by side
# in one run, against 280 x the cost of one evaluation of the same robot measured in the same run
# (`evaluate --threads 1 --repeat K`). The ratio says what learning adds to its evaluations:
# 1.0 is no overhead at 1 thread, 0.5 perfect use of 2 threads.
#
# Environment:
#   BENCH_CONFIG   configuration file (default: config/quick.yaml with revde.iterations 10, so
#                  that a run takes minutes; config/paper.yaml measures the paper's physics)
#   BENCH_REPEAT   evaluations of the single-evaluation cost (default 5)
#   BENCH_SEED     RevDE's seed (default 1)
set -euo pipefail

root="$(cd "$(dirname "$0")/../.." && pwd)"
python=/usr/bin/python3
evaluate="$root/devel/lib/lamarck_sim/evaluate"
learn="$root/devel/lib/lamarck_learning/learn"
robot="${1:-$root/config/robots/plus.yaml}"
repeat="${BENCH_REPEAT:-5}"
seed="${BENCH_SEED:-1}"

for binary in "$evaluate" "$learn"; do
  if [[ ! -x "$binary" ]]; then
    echo "bench_learning.sh: no binary at $binary (build the workspace first)" >&2
    exit 2
  fi
done
if [[ ! -f "$robot" ]]; then
  echo "bench_learning.sh: no robot file $robot" >&2
  exit 2
fi
if [[ ! "$repeat" =~ ^[1-9][0-9]*$ ]]; then
  echo "bench_learning.sh: BENCH_REPEAT must be a positive integer, not '$repeat'" >&2
  exit 2
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
if [[ -n "${BENCH_CONFIG:-}" ]]; then
  config="$(cd "$(dirname "$BENCH_CONFIG")" && pwd)/$(basename "$BENCH_CONFIG")"
else
  config="$work/bench.yaml"
  printf 'base: %s\nrevde:\n  iterations: 10\n' "$root/config/quick.yaml" > "$config"
fi

echo "robot: $robot"
echo "config: ${BENCH_CONFIG:-config/quick.yaml with revde.iterations 10}"
"$evaluate" "$robot" --config "$config" --threads 1 --repeat "$repeat" > "$work/eval.json"
"$learn" "$robot" --config "$config" --threads 1 --seed "$seed" > "$work/learn1.json"
"$learn" "$robot" --config "$config" --threads 2 --seed "$seed" > "$work/learn2.json"

"$python" - "$work/eval.json" "$work/learn1.json" "$work/learn2.json" <<'EOF'
import json, sys
evaluation = json.load(open(sys.argv[1]))
one = json.load(open(sys.argv[2]))
two = json.load(open(sys.argv[3]))
per_eval = 1.0 / evaluation["evaluations_per_second"]
n = one["evaluations"]
if two["weights"] != one["weights"]:
    sys.exit("bench_learning.sh: 1 and 2 threads learned different brains")
print("one evaluation (1 thread): %.3f s; %d x that: %.1f s" % (per_eval, n, n * per_eval))
print("%-28s %10s %12s %14s" % ("", "wall (s)", "evals/s", "ratio to n x 1"))
for name, run in (("learning, 1 sim thread", one), ("learning, 2 sim threads", two)):
    print("%-28s %10.1f %12.2f %14.3f" % (name, run["seconds"], run["evaluations_per_second"],
                                          run["seconds"] / (n * per_eval)))
print("speed-up of 2 threads over 1: %.2f; fitness %.4f -> %.4f in %d evaluations (same with both)"
      % (one["seconds"] / two["seconds"], one["fitness_before"], one["fitness_after"], n))
EOF
