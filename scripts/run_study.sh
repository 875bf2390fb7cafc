#!/usr/bin/env bash
# A study: every system over a set of seeds for one configuration, several runs at once, then
# the report of all of them.
#
#   scripts/run_study.sh CONFIG OUT_DIR --seeds SEEDS [--systems a,b,..] [--summaries DIR]
#                        [--parallel K] [--threads T] [--max-in-flight M]
#                        [--learn-deadline-floor S] [--no-pictures]
#
# e.g. scripts/run_study.sh config/pilot.yaml results/pilot --seeds 3
#
# SEEDS: N (seeds 1..N), a range A-B, or a list of both (3,7 or 1-5,9).
#
# Every finished run leaves a run summary (run_summary write): OUT_DIR/<mode>_<seed>.json beside
# its bag, and DIR/<mode>_<seed>.json with --summaries DIR. With --summaries a run whose summary
# in DIR is of a finished run of this mode, seed and configuration is not run again (its bag may
# be on another machine), and the report is made from DIR's summaries: the runs of a study split
# over machines meet there.
#
# Systems: lamarckian, darwinian, fixed_body_lamarckian, fixed_body_darwinian (default: all
# four). Runs go seed by seed (every system of seed 1, then of seed 2, ...), K at a time (default
# 1), each with T simulation threads (default 0: all cores): on the 2-core machine one run of two
# threads did the same work in 154 s that two runs of one thread each did in 289 s (docs/study.md;
# with one thread, learnings queue in the learner past the evolver's deadlines and are sent twice).
# Each run keeps M Learn requests in flight (default 2: with one or two sim threads a run has, more
# would only queue, and outlast their deadlines; 0: a whole generation).
# Every run is its own roslaunch under its own ROS master on a free port, in the namespace
# /<mode>_<seed> of the launch files, and writes OUT_DIR/<mode>_<seed>.bag and
# OUT_DIR/logs/<mode>_<seed>.log. A fixed-body control needs nothing from its main run (both
# breed their initial population from the seed alone), so runs are independent and their order
# is free.
#
# A Learn call's deadline runs from when its learner starts it (the learner names the requests it
# serves), so a wait in a learner's queue is no fault and nothing is learned twice; a learner that
# hangs falls silent and is noticed within the evolver's ~learn_silence_limit (60 s).
# --learn-deadline-floor S sets the evolver's ~learn_deadline_floor (its own default: 60 s).
#
# Resumable: a bag whose run finished (all its generations recorded, the same mode, seed and
# configuration) is skipped; an unfinished one is resumed by the evolver; so after a crash or
# Ctrl-C the same command goes on where it stopped. A run that fails (roslaunch exits non-zero,
# or its bag is not finished) is named with its log, the others go on, and the command exits 1
# at the end; the report then covers the finished runs only and says which are missing.
#
# One progress line for the whole study: runs done of all, evaluations per second since the
# command started, and the time left at that pace (redrawn in place on a terminal; into a pipe a
# line every LAMARCK_STUDY_PROGRESS_INTERVAL seconds, default 60).
set -uo pipefail
cd "$(dirname "$0")/.." || exit 2
export PATH=/usr/bin:/bin:$PATH
# The runs' logs get each line as it is written (roscpp buffers its output into a file otherwise).
export PYTHONUNBUFFERED=1 ROSCONSOLE_STDOUT_LINE_BUFFERED=1
ALL_SYSTEMS="lamarckian darwinian fixed_body_lamarckian fixed_body_darwinian"

# usage [CODE]: the usage line, then exit CODE (2, a wrong call: on stderr; 0, --help: on stdout).
usage() {
  local code="${1:-2}"
  echo "usage: run_study.sh CONFIG OUT_DIR --seeds SEEDS [--systems a,b,..] [--summaries DIR] [--parallel K]" \
       "[--threads T] [--max-in-flight M] [--learn-deadline-floor S] [--no-pictures]" \
       "(SEEDS: N for 1..N, A-B, or a list: 3,7 or 1-5,9)" >&"$((code == 0 ? 1 : 2))"
  exit "$code"
}

# expand_seeds SPEC: the seeds SPEC names, one per line, in order and without repeats; nothing
# when SPEC is malformed.
expand_seeds() {
  local part a b list=() seen=" "
  if [[ "$1" =~ ^[1-9][0-9]*$ ]]; then
    seq 1 "$1"
    return
  fi
  [[ "$1" =~ ^[1-9][0-9]*(-[1-9][0-9]*)?(,[1-9][0-9]*(-[1-9][0-9]*)?)*$ ]] || return
  IFS=, read -ra parts <<< "$1"
  for part in "${parts[@]}"; do
    a="${part%-*}" b="${part#*-}"
    [ "$a" -le "$b" ] || return
    for s in $(seq "$a" "$b"); do
      [[ "$seen" == *" $s "* ]] || { list+=("$s"); seen+="$s "; }
    done
  done
  printf '%s\n' "${list[@]}"
}

for arg in "$@"; do
  case "$arg" in -h|--help) usage 0 ;; esac
done
[ $# -ge 2 ] || usage
config="$(realpath "$1")" || usage
out="$(realpath -m "$2")"
shift 2
seeds="" systems="$ALL_SYSTEMS" summaries="" parallel=1 threads=0 max_in_flight=2 deadline_floor="" report_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seeds) seeds="${2:-}"; shift 2 ;;
    --systems) systems="${2:-}"; systems="${systems//,/ }"; shift 2 ;;
    --summaries) summaries="$(realpath -m "${2:-}")"; shift 2 ;;
    --parallel) parallel="${2:-}"; shift 2 ;;
    --threads) threads="${2:-}"; shift 2 ;;
    --max-in-flight) max_in_flight="${2:-}"; shift 2 ;;
    --learn-deadline-floor) deadline_floor="${2:-}"; shift 2 ;;
    --no-pictures) report_args+=(--no-pictures); shift ;;
    *) echo "run_study.sh: unknown argument '$1'" >&2; usage ;;
  esac
done
[ -f "$config" ] || { echo "run_study.sh: no configuration file $config" >&2; exit 2; }
mapfile -t seed_list < <(expand_seeds "$seeds")
[ ${#seed_list[@]} -gt 0 ] || { echo "run_study.sh: --seeds is required: N (seeds 1..N), A-B with A <= B, or a list such as 3,7 or 1-5,9" >&2; usage; }
[[ "$parallel" =~ ^[1-9][0-9]*$ ]] || { echo "run_study.sh: --parallel must be a positive number" >&2; exit 2; }
[[ "$threads" =~ ^[0-9]+$ ]] || { echo "run_study.sh: --threads must be a number (0: all cores)" >&2; exit 2; }
[[ "$max_in_flight" =~ ^[0-9]+$ ]] || { echo "run_study.sh: --max-in-flight must be a number (0: a generation)" >&2; exit 2; }
[ -z "$deadline_floor" ] || [[ "$deadline_floor" =~ ^[1-9][0-9]*$ ]] || { echo "run_study.sh: --learn-deadline-floor must be a positive number of seconds" >&2; exit 2; }
for system in $systems; do
  [[ " $ALL_SYSTEMS " == *" $system "* ]] || { echo "run_study.sh: unknown system '$system' (one of $ALL_SYSTEMS)" >&2; exit 2; }
done

# This repository's devel space when it is the workspace; otherwise the caller's sourced
# workspace (the repository in the src/ of another one).
set +u
if [ -f devel/setup.bash ]; then
  source devel/setup.bash
fi
set -u
rospack find lamarck_evolution > /dev/null || { echo "run_study.sh: no workspace with lamarck_evolution is sourced" >&2; exit 1; }

mkdir -p "$out/logs"
[ -z "$summaries" ] || mkdir -p "$summaries"
state="$out/logs/study"      # what the progress line reads: the plan, the runs, the running ones
mkdir -p "$state"
lamarck_evolution/scripts/plan_study "$config" --seeds "${#seed_list[@]}" --systems "${systems// /,}" --no-measure --json \
  > "$state/plan.json" || { echo "run_study.sh: cannot read the configuration $config" >&2; exit 2; }

runs=()                      # "mode seed", in the order they run
for seed in "${seed_list[@]}"; do
  for mode in $systems; do
    runs+=("$mode $seed")
  done
done
printf '%s\n' "${runs[@]}" > "$state/runs"
: > "$state/running"

# bag_state BAG MODE SEED / summary_state MODE SEED (its summary in --summaries DIR):
# "finished", "missing", "partial K G" or "foreign WHY" (lamarck_evolution/scripts/run_summary state).
bag_state() {
  lamarck_evolution/scripts/run_summary state "$1" --mode "$2" --seed "$3" --plan "$state/plan.json"
}
summary_state() {
  [ -n "$summaries" ] || { echo missing; return; }
  lamarck_evolution/scripts/run_summary state "$summaries/$1_$2.json" --mode "$1" --seed "$2" --plan "$state/plan.json"
}
# write_summary MODE SEED [WALL_SECONDS]: the run summary of a finished bag, beside it and in
# --summaries DIR; with the wall time of the launch that finished it, also the CPU time its
# processes used (recorded by run_one), over that wall time times the cores.
write_summary() {
  local bag="$out/$1_$2.bag" file cpu=() times_file="$state/cpu_$1_$2"
  if [ -n "${3:-}" ] && [ -f "$times_file" ]; then
    cpu=(--cpu-times "$(cat "$times_file")" --launch-seconds "$3" --cores "$(nproc)")
  fi
  for file in "$out/$1_$2.json" ${summaries:+"$summaries/$1_$2.json"}; do
    lamarck_evolution/scripts/run_summary write "$bag" --out "$file" "${cpu[@]}" ||
      fail "$1 seed $2: its run summary $file could not be written"
  done
}

# The study's progress line: reads the bags' generation records (the bags are complete on disk
# after every message) and the list of running runs. It replaces the shell it runs in (exec), so
# that `progress &` leaves the pid of the reader itself to stop; `(progress --once)` prints one line.
progress_tty=false
if [ -t 1 ] && [ "${LAMARCK_PROGRESS_DISPLAY:-1}" != 0 ]; then
  progress_tty=true
fi
interval="${LAMARCK_STUDY_PROGRESS_INTERVAL:-60}"
$progress_tty && interval=5
clear_line=""
$progress_tty && clear_line=$'\r\033[K'
progress() {
  exec /usr/bin/python3 - "$state" "$out" "$interval" "$progress_tty" "$@" <<'PY'
import json, os, signal, sys, time

signal.signal(signal.SIGINT, signal.SIG_DFL)  # Ctrl-C of the study: no traceback of this line's
state, out, interval, tty = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4] == "true"
once = "--once" in sys.argv[5:]
plan = json.load(open(os.path.join(state, "plan.json")))
runs = [line.split() for line in open(os.path.join(state, "runs")) if line.strip()]
generations, population, offspring = plan["generations"], plan["population"], plan["offspring"]


def bodies(count):
    """Bodies learned after `count` completed generations of a run."""
    return 0 if count == 0 else population + (count - 1) * offspring


def duration(seconds):
    if seconds is None or seconds != seconds or seconds < 0:
        return "unknown"
    s = int(seconds + 0.5)
    if s < 60:
        return f"{s} s"
    if s < 3600:
        return f"{s // 60} min {s % 60:02d} s"
    if s < 86400:
        return f"{s // 3600} h {s % 3600 // 60:02d} min"
    return f"{s // 86400} d {s % 86400 // 3600:02d} h"


cache = {}   # bag -> ((mtime, size), (generations done, evaluations so far))


def read(bag):
    try:
        stamp = (os.path.getmtime(bag), os.path.getsize(bag))
    except OSError:
        return 0, 0
    if bag in cache and cache[bag][0] == stamp:
        return cache[bag][1]
    try:
        import rosbag
        with rosbag.Bag(bag) as reader:
            records = {m.index: m.evaluations for _, m, _ in reader.read_messages(topics=["/lamarck/generations"])}
        value = (len(records), max(records.values()) if records else 0)
    except Exception:            # caught mid-write: keep the last reading
        return cache[bag][1] if bag in cache else (0, 0)
    cache[bag] = (stamp, value)
    return value


def totals():
    done = bodies_done = evaluations = 0
    for mode, seed in runs:
        count, evals = read(os.path.join(out, f"{mode}_{seed}.bag"))
        done += count >= generations
        bodies_done += bodies(min(count, generations))
        evaluations += evals
    return done, bodies_done, evaluations


# The pace counts this command's work only: what the bags held when it started (finished runs
# skipped, unfinished ones resumed) is the baseline, kept for the last line (--once).
baseline = os.path.join(state, "baseline")
if once and os.path.exists(baseline):
    start, start_bodies, start_evaluations = json.load(open(baseline))
else:
    start = time.time()
    _, start_bodies, start_evaluations = totals()
    json.dump([start, start_bodies, start_evaluations], open(baseline, "w"))
total_bodies = len(runs) * bodies(generations)
while True:
    done, bodies_done, evaluations = totals()
    try:
        running = sum(1 for line in open(os.path.join(state, "running")) if line.strip())
        failed = sum(1 for line in open(os.path.join(state, "failed")) if line.strip())
    except OSError:
        running = failed = 0
    elapsed = time.time() - start
    rate = (evaluations - start_evaluations) / elapsed if elapsed > 0 else 0.0
    body_rate = (bodies_done - start_bodies) / elapsed if elapsed > 0 else 0.0
    left = (total_bodies - bodies_done) / body_rate if body_rate > 0 else None
    line = (f"study: {done}/{len(runs)} runs done, {running} running"
            + (f", {failed} failed" if failed else "")
            + f" | {rate:.1f} evaluations/s | {duration(left)} left | {duration(elapsed)} so far")
    if tty and not once:
        sys.stdout.write("\r\033[K" + line)
    else:
        sys.stdout.write(line + "\n")
    sys.stdout.flush()
    if once:
        break
    time.sleep(interval)
PY
}

: > "$state/failed"
progress_pid=""
stop_progress() {
  if [ -n "$progress_pid" ]; then
    kill "$progress_pid" 2>/dev/null
    wait "$progress_pid" 2>/dev/null
    progress_pid=""
    $progress_tty && echo
  fi
}
declare -A run_of_pid=()     # roslaunch pid -> "mode seed"
declare -A start_of_pid=()
write_running() {
  if [ ${#run_of_pid[@]} -gt 0 ]; then
    printf '%s\n' "${run_of_pid[@]}" > "$state/running"
  else
    : > "$state/running"
  fi
}
# Ctrl-C or a kill: the running launches shut their nodes down (their bags stay complete on disk
# and are resumed by the next study command), then the command ends.
interrupted() {
  echo "${clear_line}run_study.sh: stopping the running runs; run the same command again to resume" >&2
  for pid in "${!run_of_pid[@]}"; do
    kill -TERM "$pid" 2>/dev/null
  done
  for pid in "${!run_of_pid[@]}"; do
    wait "$pid" 2>/dev/null
  done
  stop_progress
  exit 130
}
trap interrupted INT TERM

used_ports=" "
free_port() {
  local port
  while :; do
    port="$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("", 0)); print(s.getsockname()[1])')"
    [[ "$used_ports" == *" $port "* ]] || break
  done
  used_ports+="$port "
  echo "$port"
}

# stop_process PID GRACE: SIGTERM to PID, and when it still runs GRACE seconds later, SIGKILL to
# it and to every process below it; then PID is reaped. roslaunch (roscore is one) given SIGTERM
# while it is still starting shuts down what it has started so far, then starts the rest and stays
# up, deaf to any further signal but SIGKILL.
LAUNCH_GRACE=60   # s: a launch's own shutdown gives each node 15 s for SIGINT and 2 more for SIGTERM
CORE_GRACE=10     # s: a master and rosout stop in about one
stop_process() {
  local pid="$1" grace="$2" ticks
  [ -n "$pid" ] || return 0
  kill -TERM "$pid" 2>/dev/null || return 0
  for (( ticks = 0; ticks < grace * 10; ticks++ )); do
    running "$pid" || break
    sleep 0.1
  done
  if running "$pid"; then
    echo "run_study.sh: process $pid ($(ps -o args= -p "$pid" | cut -c1-60)) still ran $grace s after SIGTERM; killed"
    # shellcheck disable=SC2046  # one pid a word
    kill -KILL $(descendants "$pid") "$pid" 2>/dev/null
  fi
  wait "$pid" 2>/dev/null
  return 0
}
running() {
  local stat
  stat="$(ps -o stat= -p "$1" 2>/dev/null)"
  [ -n "$stat" ] && [[ "$stat" != Z* ]]
}
descendants() {
  local child
  for child in $(pgrep -P "$1"); do
    echo "$child"
    descendants "$child"
  done
}

# run_one MODE SEED PORT (in the background): one run under a master of its own on PORT, with the
# evolver's Learn deadline floor set to --learn-deadline-floor, when given, before the launch.
# Its exit status is roslaunch's. SIGTERM stops the launch (its bag stays resumable), then the
# master.
run_one() {
  local mode="$1" seed="$2" port="$3" launch="" core="" tries
  # Ctrl-C reaches this shell too (a subshell does not keep its parent's trap): it is left to the
  # study's own trap, which stops each run with SIGTERM, so that every run cleans up what it started.
  trap '' INT
  trap 'stop_process "$launch" "$LAUNCH_GRACE"; stop_process "$core" "$CORE_GRACE"; exit 143' TERM
  export ROS_MASTER_URI="http://localhost:$port"
  roscore -p "$port" < /dev/null &
  core=$!
  for tries in $(seq 1 150); do
    if [ -n "$deadline_floor" ]; then
      rosparam set "/${mode}_${seed}/evolver/learn_deadline_floor" "$deadline_floor" 2> /dev/null && break
    else
      rosparam get /rosdistro > /dev/null 2>&1 && break  # the master is up
    fi
    [ "$tries" -lt 150 ] || { echo "run_study.sh: the master on port $port did not come up"; stop_process "$core" "$CORE_GRACE"; exit 1; }
    sleep 0.2
  done
  roslaunch --skip-log-check lamarck_evolution "$mode.launch" config:="$config" seed:="$seed" \
    bag:="$out/${mode}_${seed}.bag" threads:="$threads" max_in_flight:="$max_in_flight" < /dev/null &
  launch=$!
  wait "$launch"
  local status=$?
  launch=""
  stop_process "$core" "$CORE_GRACE"
  # The CPU time of every process of the run (roslaunch waits for its nodes, the master is
  # waited for here): the second line of `times`, user and system.
  # (`times` in this shell itself: in a pipeline it would run in a subshell with no children.)
  times > "$state/cpu_${mode}_${seed}.times"
  tail -n 1 "$state/cpu_${mode}_${seed}.times" > "$state/cpu_${mode}_${seed}"
  exit "$status"
}

start_run() {
  local mode="$1" seed="$2" log="$out/logs/$1_$2.log" port
  port="$(free_port)"
  run_one "$mode" "$seed" "$port" >> "$log" 2>&1 &
  run_of_pid[$!]="$mode $seed"
  start_of_pid[$!]=$(date +%s)
  write_running
  echo "${clear_line}started $mode seed $seed (log $log)"
}

failures=()
fail() {
  failures+=("$1")
  echo "$1" >> "$state/failed"
  echo "${clear_line}FAILED: $1" >&2
}

finish_run() {
  local pid="$1" rc mode seed bag log verdict
  wait "$pid"
  rc=$?
  read -r mode seed <<< "${run_of_pid[$pid]}"
  local seconds=$(( $(date +%s) - start_of_pid[$pid] ))
  unset "run_of_pid[$pid]" "start_of_pid[$pid]"
  write_running
  bag="$out/${mode}_${seed}.bag"
  log="$out/logs/${mode}_${seed}.log"
  verdict="$(bag_state "$bag" "$mode" "$seed")"
  if [ "$rc" -ne 0 ] || [ "$verdict" != finished ]; then
    case "$verdict" in
      partial*) read -r _ k g <<< "$verdict"; verdict="its bag has $k of $g generations" ;;
      missing) verdict="no bag" ;;
      foreign*) verdict="its bag holds ${verdict#foreign }" ;;
      finished) verdict="its bag is finished" ;;
    esac
    fail "$mode seed $seed: roslaunch exit $rc, $verdict; log $log"
    grep -E "ERROR|FATAL|died|refused" "$log" | tail -n 3 | sed "s/^/    /" >&2
  else
    echo "${clear_line}finished $mode seed $seed in $seconds s"
    write_summary "$mode" "$seed" "$seconds"
  fi
}

each="$threads sim threads each"
[ "$threads" != 0 ] || each="each with all cores"
echo "study: $config -> $out: systems $systems, seeds $seeds (${#seed_list[@]}), $parallel run(s) at once, $each"
rm -f "$state/baseline"
progress &
progress_pid=$!
pending=("${runs[@]}")
while [ ${#pending[@]} -gt 0 ] || [ ${#run_of_pid[@]} -gt 0 ]; do
  while [ ${#pending[@]} -gt 0 ] && [ ${#run_of_pid[@]} -lt "$parallel" ]; do
    read -r mode seed <<< "${pending[0]}"
    pending=("${pending[@]:1}")
    summary="$(summary_state "$mode" "$seed")"
    case "$summary" in
      finished) echo "${clear_line}skipped $mode seed $seed: its summary is in $summaries"; continue ;;
      foreign*) fail "$mode seed $seed: $summaries/${mode}_${seed}.json holds ${summary#foreign }; move it away to run it"
                continue ;;
    esac
    verdict="$(bag_state "$out/${mode}_${seed}.bag" "$mode" "$seed")"
    case "$verdict" in
      finished) echo "${clear_line}skipped $mode seed $seed: its bag is finished"
                [ -f "$out/${mode}_${seed}.json" ] && { [ -z "$summaries" ] || [ -f "$summaries/${mode}_${seed}.json" ]; } ||
                  write_summary "$mode" "$seed" ;;
      foreign*) fail "$mode seed $seed: $out/${mode}_${seed}.bag holds ${verdict#foreign }; move it away to run it" ;;
      *) start_run "$mode" "$seed" ;;
    esac
  done
  [ ${#run_of_pid[@]} -gt 0 ] || continue
  sleep 1
  for pid in "${!run_of_pid[@]}"; do
    kill -0 "$pid" 2>/dev/null || finish_run "$pid"
  done
done
stop_progress
(progress --once)

# The report of every finished run: from the bags, or with --summaries from the summaries.
bags=()
for run in "${runs[@]}"; do
  read -r mode seed <<< "$run"
  if [ -n "$summaries" ]; then
    [ "$(summary_state "$mode" "$seed")" = finished ] && bags+=("$summaries/${mode}_${seed}.json")
  else
    [ "$(bag_state "$out/${mode}_${seed}.bag" "$mode" "$seed")" = finished ] && bags+=("$out/${mode}_${seed}.bag")
  fi
done
status=0
if [ ${#failures[@]} -gt 0 ]; then
  echo "run_study.sh: ${#failures[@]} of ${#runs[@]} runs failed:" >&2
  printf '  %s\n' "${failures[@]}" >&2
  status=1
fi
if [ ${#bags[@]} -eq 0 ]; then
  echo "run_study.sh: no finished run to report" >&2
  exit 1
fi
[ ${#failures[@]} -eq 0 ] || echo "the report covers the ${#bags[@]} finished runs only" >&2
[ -z "$summaries" ] || report_args+=(--summaries)
if ! lamarck_evolution/scripts/report.py "${bags[@]}" --out "$out/report" "${report_args[@]}" > "$out/logs/report.log" 2>&1; then
  echo "run_study.sh: the report failed; see $out/logs/report.log" >&2
  tail -n 5 "$out/logs/report.log" >&2
  exit 1
fi
echo "report: $out/report/index.html (findings: $out/report/summary.md)"
exit "$status"
