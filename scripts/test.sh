#!/usr/bin/env bash
# Second README command: installs what is missing, builds everything (library checks, tests,
# examples, benchmarks) and runs the whole test suite.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
build="${STORESEP_BUILD_DIR:-$here/build}"
jobs="${STORESEP_JOBS:-$(nproc)}"
# Ninja (scripts/setup.sh installs it); a build directory made earlier with another generator
# keeps its own.
generator=(-G Ninja)
if [[ -f "$build/CMakeCache.txt" ]]; then generator=(); fi
t0=$(date +%s)
cmake -S "$here" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$jobs"
t1=$(date +%s)
ctest --test-dir "$build" --output-on-failure -j "$jobs"
t2=$(date +%s)
echo "test.sh: build $(( t1 - t0 )) s, tests $(( t2 - t1 )) s"
