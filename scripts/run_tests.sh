#!/usr/bin/env bash
# Builds and runs every test (GoogleTest units and rostest integration tests) and summarises.
set -uo pipefail
cd "$(dirname "$0")/.."
export PATH=/usr/bin:/bin:$PATH
rm -rf build/test_results
catkin_make --source . -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release run_tests -j2
build_status=$?
catkin_test_results build --verbose > build/test_summary.txt 2>&1
cat build/test_summary.txt | tail -n 40
/usr/bin/python3 scripts/summarize_tests.py build/test_results
summary_status=$?
if [ $build_status -ne 0 ]; then
  echo "the test build or a test runner failed (exit $build_status)"
  exit 1
fi
exit $summary_status
