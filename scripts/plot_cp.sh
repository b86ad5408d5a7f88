#!/usr/bin/env bash
# Draws the surface pressure of a paneled configuration (a legacy .vtk file from
# `storesep_run --vtk DIR` or io/output/vtk_surface.hpp) as a PNG with gnuplot: every panel a
# polygon coloured by a cell field (default "Cp"), seen from below and behind the store (the
# wing's lower surface, the pylon and the store's upper side), wake cells left out.
# Usage: scripts/plot_cp.sh <file.vtk> [field] [out.png]     (out.png: beside the .vtk)
set -euo pipefail
vtk="${1:?usage: scripts/plot_cp.sh <file.vtk> [field] [out.png]}"
field="${2:-Cp}"
png="${3:-${vtk%.vtk}_${field}.png}"
[ -f "$vtk" ] || { echo "plot_cp.sh: no such file: $vtk" >&2; exit 2; }
command -v gnuplot >/dev/null || { echo "plot_cp.sh: gnuplot is not installed (Debian: gnuplot-nox)" >&2; exit 2; }
head -n 4 "$vtk" | grep -q '^DATASET POLYDATA' || { echo "plot_cp.sh: $vtk is not a legacy VTK POLYDATA file" >&2; exit 2; }
grep -q "^SCALARS $field " "$vtk" || {
  echo "plot_cp.sh: $vtk has no cell field '$field'; it has: $(sed -n 's/^SCALARS \([^ ]*\) .*/\1/p' "$vtk" | tr '\n' ' ')" >&2
  exit 2
}
data="$(mktemp)"
trap 'rm -f "$data"' EXIT
# One pm3d patch per panel, two scan lines of two points: (v0 v1 / v3 v2), a triangle as
# (v0 v1 / v2 v2), each patch its own data block (two blank lines), coloured by the 4th column.
# Axes: A (x forward, y starboard, z down), drawn with z up.
awk -v field="$field" '
  function corner(v) { printf "%.6g %.6g %.6g %.6g\n", coord[3 * v], coord[3 * v + 1], -coord[3 * v + 2], value }
  /^POINTS /   { np = $2; mode = "points"; k = 0; next }
  /^POLYGONS / { nc = $2; mode = "polys"; c = 0; next }
  /^CELL_DATA/ { mode = ""; next }
  /^SCALARS /  { mode = ($2 == field) ? "field" : (($2 == "wake") ? "wake" : "skip"); c = 0; next }
  /^LOOKUP_TABLE/ { next }
  /^VECTORS /  { mode = "skip"; next }
  mode == "points" { for (i = 1; i <= NF; ++i) { coord[k++] = $i }; next }
  mode == "polys"  { n[c] = $1; for (i = 2; i <= NF; ++i) vert[c, i - 2] = $i; ++c; next }
  mode == "field"  { val[c++] = $1; next }
  mode == "wake"   { wake[c++] = $1; next }
  END {
    for (p = 0; p < nc; ++p) {
      if (wake[p] == 1) continue
      value = val[p]
      corner(vert[p, 0]); corner(vert[p, 1]); printf "\n"
      if (n[p] == 4) { corner(vert[p, 3]); corner(vert[p, 2]) } else { corner(vert[p, 2]); corner(vert[p, 2]) }
      printf "\n\n"
    }
  }' "$vtk" > "$data"
gnuplot <<GP
set terminal pngcairo size 1400,1000 font ",11"
set output "$png"
set title "$(basename "$vtk"): $field on the panels (wakes not drawn)" noenhanced
set view equal xyz
set view 110, 35, 1.0
set xlabel "x_A [m]"; set ylabel "y_A [m]"; set zlabel "-z_A [m]"
set palette defined (-1.2 "blue", -0.4 "cyan", 0 "white", 0.4 "yellow", 1 "red")
set cbrange [-1.2:1]
set cblabel "$field"
set pm3d depthorder border lc rgb "#40000000" lw 0.3
unset key
splot "$data" using 1:2:3:4 with pm3d
GP
echo "plot_cp.sh: wrote $png"
