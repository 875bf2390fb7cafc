#!/usr/bin/env bash
# timestep_study.sh [OPTIONS]
#
# Runs the physics timestep study: the program timestep_study (lamarck_sim/src/timestep_study.cpp)
# simulates every robot at every setting and writes a CSV, then timestep_study_report.py (beside
# this script) computes the statistics with scipy and writes the markdown tables and the line
# "choice: timestep X integrator Y armature Z" to stdout; progress goes to stderr. Builds nothing:
# it runs the binary devel/lib/lamarck_sim/timestep_study of this workspace, or the one named by
# TIMESTEP_STUDY_BIN. Exit status: 0 with a choice, 1 when no setting passed, another on an error.
#
# Options are passed to the program: --seed S (1), --robots N (30), --threads T (2), --duration D
# (40), --config FILE (config/paper.yaml of this workspace), --robot-dir DIR, --screen-timestep DT,
# --screen-integrator NAME; --details FILE.csv keeps the study's CSV there (otherwise it goes to a
# temporary file, removed at the end). The full study (40 s, 30 robots, 2 threads) takes about 11
# minutes on two free cores.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
binary="${TIMESTEP_STUDY_BIN:-$root/devel/lib/lamarck_sim/timestep_study}"
report="$here/timestep_study_report.py"

if [[ ! -x "$binary" ]]; then
  echo "timestep_study.sh: no binary at $binary (build the workspace or set TIMESTEP_STUDY_BIN)" >&2
  exit 2
fi

args=()
details=""
has_config=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    -h | --help)
      # This header, then the program's own options (all but --csv, which this script gives).
      sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'
      echo
      exec "$binary" --help
      ;;
    --details)
      if [[ $# -lt 2 ]]; then
        echo "timestep_study.sh: --details needs a file name" >&2
        exit 2
      fi
      details="$2"
      shift 2
      ;;
    --details=*)
      details="${1#--details=}"
      shift
      ;;
    *)
      if [[ "$1" == --config || "$1" == --config=* ]]; then
        has_config=1
      fi
      args+=("$1")
      shift
      ;;
  esac
done
if [[ $has_config -eq 0 ]]; then
  args+=(--config "$root/config/paper.yaml")
fi
if [[ -z "$details" ]]; then
  details="$(mktemp --suffix=.csv)"
  trap 'rm -f "$details"' EXIT
fi

"$binary" "${args[@]}" --csv "$details"
"$report" "$details"
