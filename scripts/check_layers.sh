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
# One pass: every storesep include of every header and implementation file, as
# "file:line:text", judged by awk with the table above.
find . \( -name '*.hpp' -o -name '*.ipp' \) | sed 's|^\./||' | sort |
  xargs grep -Hn '^[[:space:]]*#[[:space:]]*include "storesep/' /dev/null |
  awk -F: '
    function folder(path,   f) { f = path; sub(/\/.*/, "", f); sub(/\.hpp$/, "", f); if (f == "version") f = "core"; return f }
    BEGIN {
      split("core:0 dynamics:1 environment:1 geometry:1 loads:2 aero:3 ejectors:3 constraints:3 integrators:3 " \
            "stepping:3 analysis:3 simulator:4 io:5 storesep:6 separate_compilation:7", pairs, " ")
      for (i in pairs) { split(pairs[i], kv, ":"); layer[kv[1]] = kv[2] }
    }
    {
      file = $1; line = $2; text = $0; sub(/^[^:]*:[^:]*:/, "", text)
      target = text; sub(/.*#[[:space:]]*include "storesep\//, "", target); sub(/".*/, "", target)
      from = folder(file); to = folder(target)
      if (!(from in layer)) { printf "check_layers: %s: folder '\''%s'\'' has no layer (add it to scripts/check_layers.sh)\n", file, from; bad = 1; next }
      if (!(to in layer)) { printf "check_layers: %s:%s includes storesep/%s: no such layer\n", file, line, target; bad = 1; next }
      lf = layer[from] + 0; lt = layer[to] + 0
      if (lt > lf || (lt == lf && to != from)) {
        printf "check_layers: %s:%s includes storesep/%s: '\''%s'\'' (layer %d) may not include '\''%s'\'' (layer %d)\n", file, line, target, from, lf, to, lt
        bad = 1
      }
    }
    END { exit bad }' || exit 1
echo "check_layers: every include of include/storesep/ runs down the layers"
