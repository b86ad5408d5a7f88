#!/usr/bin/env bash
# Benchmark regressions: builds storesep_bench at a baseline commit (default: the previous
# commit, HEAD~1) in a temporary worktree and at the working tree, runs both on this machine one
# after the other, and prints per benchmark the time of each, new/old, and the in-run ratios the
# benchmarks report (the library against its baseline in the same run: counters named *ratio*).
#
#   scripts/bench_compare.sh [baseline-ref] [benchmark-filter-regex]
#
# Timings are only comparable on the same machine in the same call; the ratios inside one run
# are the robust figure. A slower-by->5% line is marked "<-- slower".
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ref="${1:-HEAD~1}"
filter="${2:-.}"
work="$(mktemp -d)"
trap 'git -C "$here" worktree remove --force "$work/base" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
git -C "$here" worktree add --detach "$work/base" "$ref" >/dev/null
[[ -e "$here/../shared" && ! -e "$work/shared" ]] && ln -s "$here/../shared" "$work/shared"
build_bench() {  # build_bench <source> <build>
  cmake -S "$1" -B "$2" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSTORESEP_BUILD_TESTS=OFF \
        -DSTORESEP_BUILD_EXAMPLES=OFF >/dev/null
  cmake --build "$2" --target storesep_bench >/dev/null
}
echo "bench_compare: building $ref and the working tree"
build_bench "$work/base" "$work/build-base"
build_bench "$here" "$work/build-new"
run() { "$1/benchmarks/storesep_bench" --benchmark_filter="$filter" --benchmark_repetitions=3 \
        --benchmark_report_aggregates_only=true --benchmark_format=json > "$2" 2>/dev/null; }
run "$work/build-base" "$work/base.json"
run "$work/build-new" "$work/new.json"
python3 - "$work/base.json" "$work/new.json" "$ref" <<'PY'
import json, sys
def load(p):
    out = {}
    for b in json.load(open(p))["benchmarks"]:
        if b.get("aggregate_name") != "median": continue
        out[b["run_name"]] = b
    return out
old, new, ref = load(sys.argv[1]), load(sys.argv[2]), sys.argv[3]
print(f"{'benchmark':60s} {ref+' [ns]':>14s} {'new [ns]':>12s} {'new/old':>8s}  in-run ratios (old -> new)")
for name in sorted(set(old) | set(new)):
    o, n = old.get(name), new.get(name)
    if not o or not n:
        print(f"{name:60s} {'-' if not o else round(o['real_time']):>14} {'-' if not n else round(n['real_time']):>12}")
        continue
    r = n["real_time"] / o["real_time"]
    ratios = [f"{k} {o[k]:.3g} -> {n[k]:.3g}" for k in n if "ratio" in k and k in o]
    mark = "  <-- slower" if r > 1.05 else ""
    print(f"{name:60s} {o['real_time']:14.0f} {n['real_time']:12.0f} {r:8.3f}  {'; '.join(ratios)}{mark}")
PY
