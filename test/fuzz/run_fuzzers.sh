#!/usr/bin/env bash
# Builds the fuzz targets (docs/fuzzing.md) with clang and runs each for SECONDS (default 600),
# one after the other, starting from test/fuzz/corpus/<target>/. Afterwards the committed corpus
# is merged with what the run found into a minimal set (-merge=1). A crash, leak, timeout or
# sanitizer report leaves its input in build/fuzz/artifacts/<target>/ and makes the script exit 1.
#   test/fuzz/run_fuzzers.sh [SECONDS] [TARGET...]
# Targets: robot_body_message evaluate_request robot_file config (default: all). Needs a catkin
# build of the workspace first (the lamarck_msgs headers in devel/include).
set -uo pipefail

usage="usage: test/fuzz/run_fuzzers.sh [SECONDS] [TARGET...]
Builds the fuzz targets with clang and runs each for SECONDS (default 600), one after the other;
targets: robot_body_message evaluate_request robot_file config (default: all). See docs/fuzzing.md."
case "${1:-}" in
  -h|--help) echo "$usage"; exit 0 ;;
esac
seconds=${1:-600}
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -eq 0 ]; then
  echo "run_fuzzers.sh: SECONDS must be a whole number > 0, not '$seconds'" >&2
  echo "$usage" >&2
  exit 2
fi
shift || true
targets=("$@")
all_targets=(robot_body_message evaluate_request robot_file config)
if [ ${#targets[@]} -eq 0 ]; then
  targets=("${all_targets[@]}")
fi
for target in "${targets[@]}"; do
  if [[ " ${all_targets[*]} " != *" $target "* ]]; then
    echo "run_fuzzers.sh: no fuzz target '$target' (targets: ${all_targets[*]})" >&2
    exit 2
  fi
done
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$root/build/fuzz

cmake -S "$here" -B "$build" -DCMAKE_CXX_COMPILER=clang++ >/dev/null || exit 1
make -C "$build" --no-print-directory -j2 >/dev/null || exit 1

status=0
for target in "${targets[@]}"; do
  # The corpus the fuzzer grows while it runs: the committed one, copied.
  growing=$build/growing/$target
  mkdir -p "$growing" "$build/artifacts/$target"
  cp -n "$here/corpus/$target/"* "$growing/" 2>/dev/null
  echo "== $target: $seconds s"
  if ! "$build/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$build/artifacts/$target/" "$growing" >"$build/$target.log" 2>&1; then
    echo "   FINDING: see $build/$target.log and $build/artifacts/$target/"
    status=1
  fi
  grep -E "^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)|Done [0-9]+ runs" "$build/$target.log" |
    sed 's/^/   /'
  # Keep the corpus minimal: the committed files and the new ones, merged. The hand-made seeds
  # (named files, make_seeds.py) stay; the merged inputs are named by their SHA-1.
  merged=$build/merged/$target
  rm -rf "$merged" && mkdir -p "$merged"
  if "$build/fuzz_$target" -merge=1 "$merged" "$here/corpus/$target" "$growing" >"$build/$target.merge.log" 2>&1; then
    find "$here/corpus/$target" -type f -regextype posix-extended -regex '.*/[0-9a-f]{40}' -delete
    seeds=$(sha1sum "$here/corpus/$target/"* 2>/dev/null | cut -d' ' -f1)
    for file in "$merged/"*; do
      if ! grep -qx "$(basename "$file")" <<<"$seeds"; then
        cp "$file" "$here/corpus/$target/"
      fi
    done
    echo "   corpus: $(ls "$here/corpus/$target" | wc -l) files"
  fi
done
exit $status
