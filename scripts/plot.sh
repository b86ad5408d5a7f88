#!/usr/bin/env bash
# Plots a storesep_run output directory with gnuplot (pngcairo): trajectory.png (x, y, z,
# phi, theta, psi against t), velocities.png (u, v, w, p, q, r) and loads.png (coefficients,
# forces and moments), with the located events (piston cut-offs) as dashed lines. Titles say
# when the run had no aerodynamic loads, failed or stopped early (interrupted, a budget), or
# ran outside the aero model's validity (summary.json "warnings").
# Usage: scripts/plot.sh <output directory>
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir="${1:?usage: scripts/plot.sh <output directory of storesep_run>}"
[ -f "$dir/trajectory.csv" ] || { echo "plot.sh: no trajectory.csv in $dir" >&2; exit 2; }
command -v gnuplot >/dev/null || { echo "plot.sh: gnuplot is not installed (Debian: gnuplot-nox)" >&2; exit 2; }

# Units from the CSV headers ("# column_units: s,ft,..."), events from summary.json.
units_of() { sed -n 's/^# column_units: //p' "$1" | head -n 1 | cut -d, -f"$2"; }
len="$(units_of "$dir/trajectory.csv" 2)"
vel="$(units_of "$dir/trajectory.csv" 8)"
force="$(units_of "$dir/loads.csv" 8)"
moment="$(units_of "$dir/loads.csv" 11)"
events=""
title="$(basename "$dir")"
if [ -f "$dir/summary.json" ]; then
  events="$(awk '/"events": \[/{e=1} e && /"t":/{gsub(/[",]/, ""); printf "%s ", $2} e && /^  \]/{e=0}' "$dir/summary.json")"
  status="$(sed -n 's/^  "status": "\(.*\)",$/\1/p' "$dir/summary.json")"
  aero="$(sed -n 's/^  "aero_model": "\(.*\)",$/\1/p' "$dir/summary.json")"
  title="$title ($status; aero model: $aero)"
  [ "$aero" = "none" ] && title="$title - NO AERODYNAMIC LOADS"
  # A validity warning (flight Mach above the configuration's estimated critical Mach) marks the title.
  if grep -q '^  "warnings": \[$' "$dir/summary.json"; then
    mcrit="$(sed -n 's/^  "critical_mach_estimate": \(.*\),$/\1/p' "$dir/summary.json" | awk '{printf "%.3f", $1}')"
    title="$title - OUTSIDE THE VALIDITY OF THE METHOD (M above the estimated critical Mach${mcrit:+ $mcrit})"
  fi
  if grep -q '"partial_output": true' "$dir/summary.json"; then
    case "$status" in
      failed*) title="$title - PARTIAL: THE RUN FAILED" ;;
      *) title="$title - PARTIAL: THE RUN STOPPED EARLY" ;;  # interrupted, a step or output budget
    esac
  fi
fi
vars="dir='$dir'; len='$len'; vel='$vel'; force='$force'; moment='$moment'; ev='$events'; title='$title'"
# (gnuplot warns about the flat panels of a planar motion: "empty y range"; not worth showing)
gnuplot -e "$vars" "$here/examples/plots/trajectory.gp" 2> >(grep -v "empty y range" >&2)
gnuplot -e "$vars" "$here/examples/plots/loads.gp" 2> >(grep -v "empty y range" >&2)
echo "plot.sh: wrote $dir/trajectory.png, $dir/velocities.png, $dir/loads.png"
