#!/usr/bin/env bash
# Builds and runs every test (GoogleTest units and rostest integration tests) and summarises.
set -uo pipefail
cd "$(dirname "$0")/.."
export PATH=/usr/bin:/bin:$PATH
rm -rf build/test_results
# The build of the Makefile's: objects from ccache, paths relative to the workspace.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
catkin=(catkin_make --source . -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
# Build the test binaries in parallel, then run the tests one at a time: each rostest starts a
# master and nodes of its own, and the tests share the machine's cores.
"${catkin[@]}" tests -j2
build_status=$?
if [ $build_status -eq 0 ]; then
  # The rostests import the workspace's messages and start its nodes.
  set +u
  source devel/setup.bash
  set -u
  # --force-cmake: catkin caches the environment of its first configure, taken before the
  # messages' Python package existed; configure again so that the tests can import them.
  "${catkin[@]}" --force-cmake run_tests -j1
  build_status=$?
fi
catkin_test_results build --verbose > build/test_summary.txt 2>&1
tail -n 1 build/test_summary.txt
/usr/bin/python3 scripts/summarize_tests.py build/test_results
summary_status=$?
if [ $build_status -ne 0 ]; then
  echo "the test build or a test runner failed (exit $build_status)"
  exit 1
fi
exit $summary_status
