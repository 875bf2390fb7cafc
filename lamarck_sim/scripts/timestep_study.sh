#!/usr/bin/env bash
# timestep_study.sh [OPTIONS]
#
# Runs the physics timestep study (lamarck_sim/src/timestep_study.cpp) and writes its markdown
# table and the line "choice: timestep X integrator Y armature Z" to stdout; progress goes to
# stderr. Builds nothing: it runs the installed binary devel/lib/lamarck_sim/timestep_study of
# this workspace, or the one named by TIMESTEP_STUDY_BIN.
#
# Options are passed through: --seed S (1), --robots N (30), --threads T (2), --duration D (40),
# --config FILE (config/paper.yaml of this workspace), --robot-dir DIR, --details FILE.csv.
# The full study (40 s, 30 robots, 2 threads) takes about 11 minutes on two free cores.
set -euo pipefail

root="$(cd "$(dirname "$0")/../.." && pwd)"
binary="${TIMESTEP_STUDY_BIN:-$root/devel/lib/lamarck_sim/timestep_study}"

if [[ ! -x "$binary" ]]; then
  echo "timestep_study.sh: no binary at $binary (build the workspace or set TIMESTEP_STUDY_BIN)" >&2
  exit 2
fi

args=("$@")
has_config=0
for a in "${args[@]+"${args[@]}"}"; do
  if [[ "$a" == --config || "$a" == --config=* ]]; then
    has_config=1
  fi
done
if [[ $has_config -eq 0 ]]; then
  args+=(--config "$root/config/paper.yaml")
fi

exec "$binary" "${args[@]}"
