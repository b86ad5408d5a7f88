#!/usr/bin/env bash
# The validation report: every validation figure of the test suite beside its reference and
# tolerance, as one Markdown page with plots, out/validation/validation_report.md (+ PNGs).
#   scripts/validation_report.sh [test binary name ...]   (default: every tests/<folder> binary)
# Builds the test binaries in scripts/test.sh's build directory (build/, Release; set
# STORESEP_VALIDATION_NO_BUILD=1 to reuse what is built), runs each with STORESEP_VALIDATION_LOG
# set (tests/support/validation_figure.hpp appends one JSON line per figure), and composes the
# page: per group a table (figure, value, reference, |error|, tolerance, verdict, source), and a
# log-log plot of every series (errors against the step, the mesh, ...). A test binary that fails
# is named at the top of the page; the figures it logged are still shown.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${STORESEP_BUILD_DIR:-$here/build}"
out="$here/out/validation"
jobs="${STORESEP_JOBS:-$(nproc)}"

binaries=("$@")
if [ ${#binaries[@]} -eq 0 ]; then
  for d in "$here"/tests/*/; do
    name="$(basename "$d")"
    case "$name" in support|compile_fail|fuzz|consumer) continue ;; esac
    compgen -G "$d*_test.cpp" >/dev/null && binaries+=("storesep_${name}_tests")
  done
fi

if [ "${STORESEP_VALIDATION_NO_BUILD:-0}" != 1 ]; then
  "$here/scripts/setup.sh"
  [ -f "$build/CMakeCache.txt" ] || cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build" -j "$jobs" --target "${binaries[@]}"
fi

rm -rf "$out"
mkdir -p "$out/logs"
status_file="$out/logs/status.txt"
: >"$status_file"
for b in "${binaries[@]}"; do
  exe="$build/tests/$b"
  if [ ! -x "$exe" ]; then
    echo "$b missing" >>"$status_file"
    continue
  fi
  echo "validation_report: running $b"
  rc=0
  STORESEP_VALIDATION_LOG="$out/logs/$b.jsonl" "$exe" >"$out/logs/$b.txt" 2>&1 || rc=$?
  echo "$b $rc" >>"$status_file"
done

rev="$(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)"
python3 - "$out" "$rev" <<'PY'
import collections, datetime, json, math, os, re, subprocess, sys

out, rev = sys.argv[1], sys.argv[2]
logs = os.path.join(out, "logs")
status = [l.split() for l in open(os.path.join(logs, "status.txt")) if l.strip()]

figures = []
for binary in [s[0] for s in status]:  # in the order they ran
    name = binary + ".jsonl"
    if not os.path.exists(os.path.join(logs, name)):
        continue
    for n, line in enumerate(open(os.path.join(logs, name)), 1):
        try:
            f = json.loads(line)
        except ValueError:
            print(f"validation_report: {name}:{n}: unreadable line skipped", file=sys.stderr)
            continue
        f["binary"] = binary
        figures.append(f)

def verdict(f):
    v, r, t = f.get("value"), f.get("reference"), f.get("tolerance")
    if v is None or r is None:
        return "FAIL", None          # a non-finite value or reference
    err = abs(v - r)
    if t is None:
        return "info", err           # a series point the test does not assert on its own
    return ("pass" if err <= t else "FAIL"), err

def num(x):
    if x is None:
        return "—"
    if x == 0:
        return "0"
    a = abs(x)
    return f"{x:.6g}" if 1e-3 <= a < 1e6 else f"{x:.3e}"

def md(s):
    return str(s).replace("|", "\\|").replace("\n", " ")

groups = collections.OrderedDict()
for f in figures:
    groups.setdefault(f["group"], []).append(f)

counts = collections.Counter(verdict(f)[0] for f in figures)
lines = []
lines.append("# storesep validation report")
lines.append("")
lines.append(f"Commit `{rev}`, generated {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC "
             "by `scripts/validation_report.sh`. Every figure below is asserted by a test of the suite "
             "(its name in the last column); |error| = |value − reference| and the verdict is "
             "|error| ≤ tolerance, the tolerance the test asserts (its justification is in the test's comment). "
             "'info': a point of a plotted series whose asserted figure is the order or the ratio beside it.")
lines.append("")
lines.append(f"**{len(figures)} figures: {counts['pass']} pass, {counts['FAIL']} fail, {counts['info']} informational.**")
lines.append("")
lines.append("| test binary | exit status |")
lines.append("|---|---|")
for s in status:
    st = "not built" if s[1] == "missing" else ("passed" if s[1] == "0" else f"**FAILED ({s[1]})**")
    lines.append(f"| `{s[0]}` | {st} |")
lines.append("")
lines.append("## Contents")
lines.append("")
for g in groups:
    anchor = re.sub(r"[^a-z0-9 -]", "", g.lower()).replace(" ", "-")
    lines.append(f"- [{g}](#{anchor}) ({len(groups[g])})")
lines.append("")

plot_no = 0
for g, fs in groups.items():
    lines.append(f"## {g}")
    lines.append("")
    lines.append("| figure | value | reference | \\|error\\| | tolerance | verdict | unit | source | test |")
    lines.append("|---|---|---|---|---|---|---|---|---|")
    for f in fs:
        v, err = verdict(f)
        vv = f"**{v}**" if v == "FAIL" else v
        lines.append(f"| {md(f['name'])} | {num(f.get('value'))} | {num(f.get('reference'))} | {num(err)} | "
                     f"{num(f.get('tolerance'))} | {vv} | {md(f.get('unit', ''))} | {md(f.get('source', ''))} | "
                     f"{md(f.get('test', ''))} (`{f['binary']}`) |")
    lines.append("")
    series = collections.OrderedDict()
    for f in fs:
        if "series" in f and f.get("value") is not None and f.get("parameter") is not None:
            series.setdefault(f["series"], {})[f["parameter"]] = f["value"]  # a repeated run overwrites
    if series:
        plot_no += 1
        stem = f"plot_{plot_no:02d}"
        pnames = sorted({f.get("parameter_name", "") for f in fs if "series" in f})
        data = os.path.join(out, stem + ".dat")
        with open(data, "w") as d:
            for sname, pts in series.items():
                d.write(f"# {sname}\n")
                for x in sorted(pts):
                    d.write(f"{x!r} {pts[x]!r}\n")
                d.write("\n\n")
        positive = all(x > 0 and y > 0 for pts in series.values() for x, y in pts.items())
        units = sorted({f.get("unit", "") for f in fs if "series" in f} - {""})
        gp = [f"set terminal pngcairo size 900,700 noenhanced",
              f"set output '{os.path.join(out, stem + '.png')}'",
              f"set title {json.dumps(g)}",
              f"set xlabel {json.dumps(', '.join(pnames))}",
              f"set ylabel {json.dumps('value' + (' [' + ', '.join(units) + ']' if units else ''))}",
              "set grid", "set key below", "set format y '%.1e'"]
        if positive:
            gp += ["set logscale xy", "set format x '%.1e'"]
        plots = [f"'{data}' index {i} using 1:2 with linespoints lw 2 title {json.dumps(s)}"
                 for i, s in enumerate(series)]
        gp.append("plot " + ", ".join(plots))
        try:
            subprocess.run(["gnuplot"], input="\n".join(gp) + "\n", text=True, check=True,
                           capture_output=True)
            lines.append(f"![{g}]({stem}.png)")
            if positive:
                lines.append("")
                lines.append("*Log-log axes: a straight line of slope p is convergence of order p.*")
        except (OSError, subprocess.CalledProcessError) as e:
            lines.append(f"*(plot not made: gnuplot failed: {getattr(e, 'stderr', e)})*")
        lines.append("")

open(os.path.join(out, "validation_report.md"), "w").write("\n".join(lines) + "\n")
print(f"validation_report: {len(figures)} figures, {counts['pass']} pass, {counts['FAIL']} fail, "
      f"{counts['info']} informational; {plot_no} plots")
PY
echo "validation_report: $out/validation_report.md"
