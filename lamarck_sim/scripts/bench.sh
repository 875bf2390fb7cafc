#!/usr/bin/env bash
# bench.sh [ROBOT.yaml ...]
#
# Compares the cost of one evaluation through the `evaluate` command (controller, steering,
# sampling and bookkeeping included) with MuJoCo's raw stepping of the same model
# (`mujoco-testspeed` on the MJCF that the simulator builds), for each example robot in
# config/robots/*.yaml or the robot files given. Target: ratio <= 1.15.
#
# Environment:
#   BENCH_REPEAT      evaluations per evaluate call (default 3); testspeed steps as many
#   BENCH_CONFIG      configuration file (default: config/paper.yaml of this workspace)
#   LAMARCK_EVALUATE  the evaluate binary (default: devel/lib/lamarck_sim/evaluate)
#   MUJOCO_TESTSPEED  the testspeed binary (default: mujoco-testspeed on the PATH)
#
# Each side runs twice, interleaved, and the minimum is kept to damp the noise of a shared
# machine. testspeed runs with one thread and ctrlnoise 0 (all controls stay 0), so its robot
# lies still while the evaluated one walks: a robot that rests flat has several times the
# contacts it has while walking, so its testspeed time is too high (the note printed at the end).
# The MJCF that evaluate writes has the core at z = 0, half inside the ground (the simulator
# lifts the robot only when an evaluation starts), so before testspeed runs it this script
# adds the keyframe "test" (which testspeed starts from) holding the same start pose: the
# robot lifted until its lowest box corner touches the ground.
set -euo pipefail

root="$(cd "$(dirname "$0")/../.." && pwd)"
python=/usr/bin/python3
evaluate="${LAMARCK_EVALUATE:-$root/devel/lib/lamarck_sim/evaluate}"
config_command="$(dirname "$evaluate")/config"
testspeed="${MUJOCO_TESTSPEED:-$(command -v mujoco-testspeed || true)}"
config="${BENCH_CONFIG:-$root/config/paper.yaml}"
repeat="${BENCH_REPEAT:-3}"

if [[ ! -x "$evaluate" || ! -x "$config_command" ]]; then
  echo "bench.sh: no evaluate and config binaries in $(dirname "$evaluate") (build the workspace or set LAMARCK_EVALUATE)" >&2
  exit 2
fi
if [[ -z "$testspeed" || ! -x "$testspeed" ]]; then
  echo "bench.sh: mujoco-testspeed not found (Debian package libmujoco-samples, or set MUJOCO_TESTSPEED)" >&2
  exit 2
fi
if [[ ! "$repeat" =~ ^[1-9][0-9]*$ ]]; then
  echo "bench.sh: BENCH_REPEAT must be a positive integer, not '$repeat'" >&2
  exit 2
fi

if [[ $# -gt 0 ]]; then
  robots=("$@")
else
  shopt -s nullglob
  robots=("$root"/config/robots/*.yaml)
  shopt -u nullglob
fi
if [[ ${#robots[@]} -eq 0 ]]; then
  echo "bench.sh: no robot files in $root/config/robots" >&2
  exit 2
fi

# The task duration of the configuration as the suite reads it (base files merged, defaults).
duration="$("$config_command" "$config" --key task.duration)"

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# evaluate ROBOT XML -> "seconds_per_evaluation timestep integrator stable stepping_seconds_per_evaluation"
run_evaluate() {
  local status=0 json
  json="$("$evaluate" "$1" --config "$config" --threads 1 --repeat "$repeat" --mjcf "$2")" || status=$?
  if [[ $status -ne 0 && $status -ne 3 ]]; then
    echo "bench.sh: evaluate failed on $1 (exit $status): $json" >&2
    return 1
  fi
  "$python" -c '
import json, sys
d = json.loads(sys.argv[1])
print(d["seconds_per_evaluation"], repr(float(d["timestep"])), d["integrator"], "yes" if d["stable"] else "no",
      d["stepping_seconds_per_evaluation"])
' "$json"
}

# start_pose IN.xml OUT.xml: adds the keyframe "test" with the simulator's start pose.
start_pose() {
  "$python" - "$1" "$2" <<'EOF'
import sys
import xml.etree.ElementTree as ET
import numpy as np

source, target = sys.argv[1], sys.argv[2]
tree = ET.parse(source)
root = tree.getroot()

def frame(element):
    position = np.array([float(v) for v in element.get("pos", "0 0 0").split()])
    rotation = np.eye(3)
    if element.get("xyaxes"):
        a = np.array([float(v) for v in element.get("xyaxes").split()])
        x = a[:3] / np.linalg.norm(a[:3])
        y = a[3:] - x * np.dot(x, a[3:])
        y /= np.linalg.norm(y)
        rotation = np.column_stack([x, y, np.cross(x, y)])
    return position, rotation

lowest = [np.inf]
nq = [0]

def walk(body, parent_position, parent_rotation):
    p, r = frame(body)
    position = parent_position + parent_rotation @ p
    rotation = parent_rotation @ r
    for child in body:
        if child.tag == "freejoint" or (child.tag == "joint" and child.get("type") == "free"):
            nq[0] += 7
        elif child.tag == "joint":
            nq[0] += {"ball": 4}.get(child.get("type", "hinge"), 1)
        elif child.tag == "geom" and child.get("type") == "box":
            gp, gr = frame(child)
            centre = position + rotation @ gp
            axes = rotation @ gr
            half = [float(v) for v in child.get("size").split()]
            reach = sum(abs(axes[2, k]) * half[k] for k in range(3))
            lowest[0] = min(lowest[0], centre[2] - reach)
        elif child.tag == "body":
            walk(child, position, rotation)

world = root.find("worldbody")
robots = world.findall("body")
if len(robots) != 1 or root.find("keyframe") is not None:
    tree.write(target)  # not the simulator's layout, or a keyframe already: leave it alone
    sys.exit(0)
core = robots[0]
base, _ = frame(core)
walk(core, np.zeros(3), np.eye(3))
if not np.isfinite(lowest[0]):
    tree.write(target)
    sys.exit(0)
qpos = np.zeros(nq[0])
qpos[0:3] = [base[0], base[1], base[2] - lowest[0]]
qpos[3] = 1.0
keyframe = ET.SubElement(root, "keyframe")
ET.SubElement(keyframe, "key", name="test", qpos=" ".join(repr(float(v)) for v in qpos))
tree.write(target)
EOF
}

# testspeed XML NSTEPS -> "seconds_for_NSTEPS contacts_per_step"
run_testspeed() {
  local out
  out="$("$testspeed" "$1" "$2" 1 0)"
  "$python" -c '
import re, sys
text, steps = sys.argv[1], int(sys.argv[2])
# "Steps per second" has more digits than "Simulation time" (printed to 0.01 s).
m = re.search(r"Steps per second\s*:\s*([0-9.eE+-]+)", text)
if m:
    seconds = steps / float(m.group(1))
else:
    m = re.search(r"Simulation time\s*:\s*([0-9.eE+-]+)\s*s", text)
    if not m:
        sys.exit("bench.sh: cannot parse the mujoco-testspeed output:\n" + text)
    seconds = float(m.group(1))
c = re.search(r"Contacts per step\s*:\s*([0-9.eE+-]+)", text)
print(seconds, c.group(1) if c else "n/a")
' "$out" "$2"
}

min() { "$python" -c 'import sys; print(min(float(a) for a in sys.argv[1:]))' "$@"; }

echo "# Evaluation cost vs raw MuJoCo stepping"
echo
echo "config: $config, duration ${duration} s, evaluate --threads 1 --repeat $repeat, testspeed 1 thread ctrlnoise 0, best of 2 interleaved runs"
echo
echo "| robot | timestep | integrator | steps per evaluation | evaluate (s/eval) | testspeed (s/eval) | ratio | testspeed contacts/step | its own mj_step (s/eval) | evaluate / own mj_step | stable |"
echo "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---|"

ratios=()
own_ratios=()
for robot in "${robots[@]}"; do
  name="$(basename "$robot" .yaml)"
  xml="$tmp/$name.xml"
  posed="$tmp/$name.test.xml"
  eval_times=()
  own_ratio_rounds=()
  own_steps=()
  speed_times=()
  steps=""
  for round in 1 2; do
    read -r seconds timestep integrator stable stepping < <(run_evaluate "$robot" "$xml")
    eval_times+=("$seconds")
    own_steps+=("$stepping")
    own_ratio_rounds+=("$("$python" -c 'import sys; print(float(sys.argv[1]) / float(sys.argv[2]))' "$seconds" "$stepping")")
    if [[ -z "$steps" ]]; then
      steps="$("$python" -c 'import sys; print(round(float(sys.argv[1]) / float(sys.argv[2])))' "$duration" "$timestep")"
    fi
    if [[ $round -eq 1 ]]; then
      start_pose "$xml" "$posed"
    fi
    read -r total contacts < <(run_testspeed "$posed" $((steps * repeat)))
    speed_times+=("$("$python" -c 'import sys; print(float(sys.argv[1]) / int(sys.argv[2]))' "$total" "$repeat")")
    echo "  $name round $round: evaluate ${seconds} s, testspeed ${speed_times[-1]} s" >&2
  done
  e="$(min "${eval_times[@]}")"
  t="$(min "${speed_times[@]}")"
  ratio="$("$python" -c 'import sys; print("%.3f" % (float(sys.argv[1]) / float(sys.argv[2])))' "$e" "$t")"
  ratios+=("$ratio")
  own="$(min "${own_steps[@]}")"
  own_ratio="$("$python" -c 'import sys; print("%.3f" % min(float(a) for a in sys.argv[1:]))' "${own_ratio_rounds[@]}")"
  own_ratios+=("$own_ratio")
  printf '| %s | %s | %s | %s | %.3f | %.3f | %s | %s | %.3f | %s | %s |\n' "$name" "$timestep" "$integrator" "$steps" "$e" "$t" \
    "$ratio" "$contacts" "$own" "$own_ratio" "$stable"
done

echo
"$python" -c '
import sys
r = [float(a) for a in sys.argv[1:]]
mean = sum(r) / len(r)
print("mean ratio evaluate / testspeed: %.3f over %d robots (target <= 1.15: %s)" % (mean, len(r), "met" if mean <= 1.15 else "not met"))
' "${ratios[@]}"
"$python" -c '
import sys
r = [float(a) for a in sys.argv[1:]]
print("mean ratio evaluate / its own mj_step time: %.3f over %d robots (the same walk on both sides; target <= 1.15: %s)"
      % (sum(r) / len(r), len(r), "met" if max(r) <= 1.15 else "not met"))
' "${own_ratios[@]}"
echo
echo "note: testspeed steps the robot with all controls 0, lying still; a robot that rests flat on the"
echo "ground has more contacts (see contacts/step) than while it walks, which makes testspeed slower"
echo "and the ratio too low: only rows whose resting contacts match the walking ones compare like with like."
echo "The last ratio compares each evaluation with the mj_step calls inside it (timed in the simulator),"
echo "so the physics on both sides is the same walk: it is the overhead of everything but MuJoCo."
