#!/usr/bin/env bash
# The flagship runs: the WL/AD generic store released by its two ejector pistons (report 003
# Table 1 / D.5) from the WL/AD wing and pylon, with report 002's engineering aero (slender-body
# store loads in the vortex-lattice flowfield, through a precomputed grid):
#   out/generic_store_release/       M 0.95 (report 003's condition; above the configuration's
#                                    estimated critical Mach: the run warns that its results are
#                                    outside the method's validity, and the plots say so)
#   out/generic_store_release_m06/   the subsonic companion, M 0.6 at the same altitude
#   out/generic_store_release/release_overlay.png   both releases together (x, y, z, phi, theta, psi)
#   out/generic_store_release/aero_models/          the aero-model comparison at M 0.95 (none,
#                                    freestream slender body, lattice grid, lattice direct, 3-D
#                                    panel method: carriage loads and trajectories side by side;
#                                    the panel and lattice runs carry the validity warning)
#   out/generic_store_release_m06/aero_models/      the same comparison at M 0.6, inside validity
#   out/generic_store_release_m06_panel/            the M 0.6 release with the panel method's store
#                                    loads, its paneled configuration at carriage
#                                    (panel_carriage.vtk: Cp, mu, sigma, velocity, wakes, for
#                                    ParaView) and panel_carriage_Cp.png (scripts/plot_cp.sh)
#   out/generic_store_release_fp/    M 0.95 with the slender-body store in the aircraft's coupled
#                                    full-potential flowfield (report 000, issue 11; through the
#                                    grid), and fp_overlay.png: it beside the linear (lattice) release
#   out/generic_store_release_m06_fp/  the same at M 0.6, and fp_overlay.png beside the M 0.6 lattice release
#   out/generic_store_release_fp_aero/  M 0.95 with the store's loads from the coupled full-potential
#                                    method (store and aircraft paneled together with the field's
#                                    volume sources at every pose), fp_overlay.png beside the
#                                    slender body in the full-potential flowfield
#   out/generic_store_release_fp_synthesis/  M 0.95, report 000's data synthesis: the full-potential
#                                    increments on the freestream anchor, the carriage anchor near
#                                    carriage; fp_overlay.png beside the full-potential release
# Installs what is missing, configures and builds the example programs in build/ (or
# $STORESEP_BUILD_DIR); works from a fresh clone. The store and wing/pylon dimensions are
# open-literature approximations (see the case files' notes).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
build="${STORESEP_BUILD_DIR:-$here/build}"
jobs="${STORESEP_JOBS:-$(nproc)}"
generator=(-G Ninja)   # as scripts/test.sh: an existing build directory keeps its generator
if [[ -f "$build/CMakeCache.txt" ]]; then generator=(); fi
cmake -S "$here" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DSTORESEP_BUILD_EXAMPLES=ON
cmake --build "$build" --target storesep_run storesep_compare_aero -j "$jobs"
cd "$here"
out="$here/out/generic_store_release"
out06="$here/out/generic_store_release_m06"
"$build/examples/storesep_run" examples/cases/generic_store_release.json --out "$out"
"$here/scripts/plot.sh" "$out"
"$build/examples/storesep_run" examples/cases/generic_store_release_m06.json --out "$out06"
"$here/scripts/plot.sh" "$out06"

# Both releases in one figure (the CSVs are in the same units: ft-slug-lbf).
len="$(sed -n 's/^# column_units: //p' "$out/trajectory.csv" | head -n 1 | cut -d, -f2)"
gnuplot -e "files='$out/trajectory.csv $out06/trajectory.csv'; labels='M0.95(outside-validity) M0.6'; \
out='$out/release_overlay.png'; len='$len'; title='generic store release from the WL/AD pylon: M 0.95 and M 0.6'" \
  "$here/examples/plots/overlay.gp"
echo "flagship.sh: wrote $out/release_overlay.png"

# The aero models on the same release (about two minutes each: the panel method runs with 1 ms
# steps; the direct lattice evaluation is left out at M 0.6).
"$build/examples/storesep_compare_aero" examples/cases/generic_store_release.json --out "$out/aero_models"
"$build/examples/storesep_compare_aero" examples/cases/generic_store_release_m06.json --out "$out06/aero_models" --no-direct

# The 3-D panel method's release at M 0.6 (about 15 s: a 5 ms held aero step, the case's
# aero.step) and the picture of its carriage Cp.
outp="$here/out/generic_store_release_m06_panel"
"$build/examples/storesep_run" examples/cases/generic_store_release_m06_panel.json --out "$outp" --vtk "$outp"
"$here/scripts/plot.sh" "$outp"
"$here/scripts/plot_cp.sh" "$outp/panel_carriage.vtk" Cp "$outp/panel_carriage_Cp.png"

# The coupled full-potential flowfield at M 0.95 (the case's note has the measured set-up and run
# times and the coupling's convergence: on 2 cores its set-up did not finish in 10 min). The
# runner refuses a coupling that does not converge (aero.flowfield.full_potential.unconverged
# "error"); the run is stopped after STORESEP_FP_TIMEOUT seconds (default 1800). Either way the
# script says so and goes on.
# fp_release CASE OUT LINEAR_OUT MACH_TEXT [LABELS TITLE]: the full-potential release and its
# overlay on the linear one (or on another release: LABELS and TITLE say which).
fp_release() {
  local case_path="$1" outdir="$2" linear="$3" mach="$4"
  local labels="${5:-lattice(linear) full-potential}"
  local what="${6:-linear (vortex lattice) and full-potential flowfields}"
  if timeout "${STORESEP_FP_TIMEOUT:-1800}" "$build/examples/storesep_run" "$case_path" --out "$outdir"; then
    "$here/scripts/plot.sh" "$outdir"
    gnuplot -e "files='$linear/trajectory.csv $outdir/trajectory.csv'; labels='$labels'; \
out='$outdir/fp_overlay.png'; len='$len'; title='generic store release at M $mach: $what'" \
      "$here/examples/plots/overlay.gp"
    echo "flagship.sh: wrote $outdir/fp_overlay.png"
  else
    echo "flagship.sh: the full-potential release at M $mach was refused or stopped (the message above); see the case's note" >&2
  fi
}
fp_release examples/cases/generic_store_release_fp.json "$here/out/generic_store_release_fp" "$out" 0.95
fp_release examples/cases/generic_store_release_m06_fp.json "$here/out/generic_store_release_m06_fp" "$out06" 0.6
# The full-potential store loads at M 0.95 (aero model "full_potential": the store paneled with
# the aircraft in the coupled field at every pose), overlaid on the slender body in that field.
fp_release examples/cases/generic_store_release_fp_aero.json "$here/out/generic_store_release_fp_aero" \
  "$here/out/generic_store_release_fp" 0.95 "slender-body(FP-flowfield) full-potential(store-loads)" \
  "slender body in the full-potential flowfield and full-potential store loads"
# Report 000's data synthesis at M 0.95: the full-potential computation's interference increments
# on the freestream anchor, the carriage anchor from report 003's numbers blended in near
# carriage (the case's aero comments); overlaid on the full-potential release it starts from.
fp_release examples/cases/generic_store_release_fp_synthesis.json "$here/out/generic_store_release_fp_synthesis" \
  "$here/out/generic_store_release_fp" 0.95 "full-potential synthesis(carriage-anchor)" \
  "full-potential flowfield alone and in report 000's data synthesis"
