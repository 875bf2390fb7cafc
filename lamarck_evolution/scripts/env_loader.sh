#!/usr/bin/env bash
# The env-loader of launch/cluster.launch's <machine> entries: roslaunch runs it on each host
# (over ssh for remote ones) with the node's command line as arguments. It sources the suite's
# workspace on that host, then runs the node.
#
# The workspace is LAMARCK_SETUP (a setup.bash) when set in the host's environment; otherwise
# the setup.bash of the workspace this script belongs to: an install space (this script in
# share/lamarck_evolution/scripts/), or a source tree with its devel space (this script in
# lamarck_evolution/scripts/ of the repository, which is the workspace or sits in its src/).
# Every host needs the suite at the same path, built the same way.
set -e
if [ "${1:-}" = "--help" ] || [ "${1:-}" = "-h" ] || [ $# -eq 0 ]; then
  echo "usage: env_loader.sh COMMAND [ARG ...]: runs COMMAND in the suite's workspace (LAMARCK_SETUP or the nearest setup.bash)"
  [ $# -eq 0 ] && exit 2
  exit 0
fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
setup="${LAMARCK_SETUP:-}"
if [ -z "$setup" ]; then
  for candidate in "$here/../../../setup.bash" "$here/../../devel/setup.bash" "$here/../../../../devel/setup.bash"; do
    if [ -f "$candidate" ]; then
      setup="$candidate"
      break
    fi
  done
fi
if [ -z "$setup" ] || [ ! -f "$setup" ]; then
  echo "env_loader.sh: no workspace setup.bash found near $here; set LAMARCK_SETUP" >&2
  exit 1
fi
# Debian's python3 (with catkin_pkg) before any other.
export PATH="/usr/bin:/bin:$PATH"
set +u
# shellcheck disable=SC1090
source "$setup"
exec "$@"
