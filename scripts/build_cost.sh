#!/usr/bin/env bash
# The cost of a Ninja build, from its .ninja_log: CPU-seconds of every compile and link step
# (summed over the parallel jobs), the heaviest translation units, and the wall time of the
# build's span. With a second build directory, the two side by side per step.
#
#   scripts/build_cost.sh [build-dir] [baseline-build-dir] [top-N]
#
# Only the last build of each output is counted (Ninja's log keeps every build: a partial
# rebuild shows only what it rebuilt), so run it after a cold build for the full cost.
set -euo pipefail
build="${1:-build}"
base="${2:-}"
top="${3:-15}"
summarise() {  # summarise <dir>: "seconds<TAB>output" per step, the last build of each output
  awk -F'\t' 'NR > 1 { d[$4] = ($2 - $1) / 1000.0 } END { for (o in d) printf "%.2f\t%s\n", d[o], o }' "$1/.ninja_log" | sort -rn
}
[[ -f "$build/.ninja_log" ]] || { echo "build_cost: $build/.ninja_log not found (a Ninja build: scripts/test.sh makes one)" >&2; exit 2; }
summarise "$build" > /tmp/build_cost.$$
awk -F'\t' '{ s += $1; n++; if ($2 ~ /\.o$/) { c += $1; m++ } }
            END { printf "build_cost: %s: %d steps, %.0f CPU-s (%d compiles %.0f CPU-s, mean %.1f s)\n", dir, n, s, m, c, (m ? c / m : 0) }' \
    dir="$build" /tmp/build_cost.$$
echo "build_cost: heaviest $top steps [CPU-s]:"
head -n "$top" /tmp/build_cost.$$ | awk -F'\t' '{ printf "  %8.1f  %s\n", $1, $2 }'
if [[ -n "$base" ]]; then
  summarise "$base" > /tmp/build_cost_base.$$
  awk -F'\t' 'NR == FNR { b[$2] = $1; tb += $1; next } { t += $1 } END { printf "build_cost: baseline %s: %.0f CPU-s; this build %.0f CPU-s (ratio %.2f)\n", base, tb, t, (tb ? t / tb : 0) }' \
      base="$base" /tmp/build_cost_base.$$ /tmp/build_cost.$$
  rm -f /tmp/build_cost_base.$$
fi
rm -f /tmp/build_cost.$$
