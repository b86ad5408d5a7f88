#!/usr/bin/env bash
# The include direction of include/storesep/: a header may include only its own folder and the
# layers below it. Policies (layer 3) do not include one another's folders. Fails, naming each
# include that runs up or across, so the layering in README.md ("Layout") stays true.
#
#   0  core                                   vocabulary: scalar, frames, state, errors, archive
#   1  dynamics  environment  geometry        the store, the air, the shapes
#   2  loads                                  what policies see and return (run_context, ...)
#   3  aero  ejectors  constraints  integrators  stepping  analysis      the policies
#   4  simulator                              the engine (simulator.hpp, simulator/)
#   5  io                                     case files, output, erased policies
#   6  storesep.hpp                           the umbrella header
#   7  separate_compilation.hpp               every implementation file (compiled-once form)
set -euo pipefail
root="${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
cd "$root/include/storesep"
layer_of() {
  case "$1" in
    core) echo 0 ;;
    dynamics|environment|geometry) echo 1 ;;
    loads) echo 2 ;;
    aero|ejectors|constraints|integrators|stepping|analysis) echo 3 ;;
    simulator) echo 4 ;;
    io) echo 5 ;;
    storesep) echo 6 ;;
    separate_compilation) echo 7 ;;
    *) echo "" ;;
  esac
}
bad=0
while IFS= read -r file; do
  from="${file%%/*}"; from="${from%.hpp}"; [[ "$from" == version ]] && from=core
  lf="$(layer_of "$from")"
  if [[ -z "$lf" ]]; then echo "check_layers: $file: folder '$from' has no layer (add it to scripts/check_layers.sh)"; bad=1; continue; fi
  while IFS= read -r line; do
    target="$(sed -E 's|.*#[[:space:]]*include "storesep/([^"]+)".*|\1|' <<<"${line#*:}")"
    to="${target%%/*}"; to="${to%.hpp}"; [[ "$to" == version ]] && to=core
    lt="$(layer_of "$to")"
    if [[ -z "$lt" ]]; then echo "check_layers: $file:${line%%:*} includes storesep/$target: no such layer"; bad=1; continue; fi
    if (( lt > lf )) || { (( lt == lf )) && [[ "$to" != "$from" ]]; }; then
      echo "check_layers: $file:${line%%:*} includes storesep/$target: '$from' (layer $lf) may not include '$to' (layer $lt)"
      bad=1
    fi
  done < <(grep -n '^[[:space:]]*#[[:space:]]*include "storesep/' "$file" || true)
done < <(find . -name '*.hpp' -o -name '*.ipp' | sed 's|^\./||' | sort)
if (( bad )); then exit 1; fi
echo "check_layers: every include of include/storesep/ runs down the layers"
