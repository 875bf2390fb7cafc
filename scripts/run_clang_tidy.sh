#!/usr/bin/env bash
# clang-tidy with its default checks (the clang static analyzer and the compiler's diagnostics) on
# every translation unit the build compiles, as many at once as the machine has cores. Prints each
# warning with its place and a count, and exits 1 when there is any (2 when it cannot run).
#
#   make tidy        (about 8 minutes on 2 cores; not part of `make test`)
set -uo pipefail
cd "$(dirname "$0")/.." || exit 2
export PATH=/usr/bin:/bin:$PATH
command -v clang-tidy > /dev/null || { echo "run_clang_tidy.sh: clang-tidy is not installed (apt-get install clang-tidy)" >&2; exit 2; }
[ -d build ] || { echo "run_clang_tidy.sh: no build/ here: run make build first" >&2; exit 2; }
cmake -DCMAKE_EXPORT_COMPILE_COMMANDS=ON build > /dev/null 2>&1 || { echo "run_clang_tidy.sh: cmake failed in build/" >&2; exit 2; }
mapfile -t units < <(/usr/bin/python3 -c '
import json
print("\n".join(sorted({entry["file"] for entry in json.load(open("build/compile_commands.json"))})))')
[ ${#units[@]} -gt 0 ] || { echo "run_clang_tidy.sh: build/compile_commands.json names no file" >&2; exit 2; }
found="$(printf '%s\n' "${units[@]}" | xargs -P "$(nproc)" -n 1 clang-tidy -p build --quiet 2>/dev/null |
  grep -E '(warning|error): ')"
count=$(printf '%s' "$found" | grep -c . || true)
[ -z "$found" ] || printf '%s\n' "$found"
echo "clang-tidy: ${count} warnings in ${#units[@]} translation units"
[ "$count" -eq 0 ]
