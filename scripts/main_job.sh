#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The package's main job, run by `bash scripts/bootstrap.sh run` after the build (devel space sourced):
# a short headless evaluation on a bundled city (all four methods, a few trials), then the Table 1 layout.
# Environment: AJL_SCENARIO (dir), AJL_TRIALS [4], AJL_ITERATIONS [30], AJL_PROFILE [best], AJL_OUT [out/main],
# AJL_BUILD_DIR [build]. The full evaluation and its numbers: docs/RESULTS.md.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${AJL_BUILD_DIR:-$here/build}/devel/lib/active_jammer_localization"
scenario="${AJL_SCENARIO:-}"
if [ -z "$scenario" ]; then
  for s in munich_core munich etoile_square etoile tiny_canyon; do
    if [ -f "$here/maps/$s/scenario.yaml" ]; then scenario="$here/maps/$s"; break; fi
  done
fi
if [ -z "$scenario" ]; then
  scenario=$(dirname "$(ls "$here"/maps/*/scenario.yaml 2>/dev/null | head -n 1)")
fi
[ -f "$scenario/scenario.yaml" ] || { echo "main_job: no bundled scenario found under maps/" >&2; exit 1; }

out="${AJL_OUT:-$here/out/main}"
mkdir -p "$out"
if [ -x "$bin/ajl_eval" ]; then
  echo "main_job: ajl_eval on $scenario (profile ${AJL_PROFILE:-best}, ${AJL_TRIALS:-4} trials x ${AJL_ITERATIONS:-30} iterations, 4 methods)"
  "$bin/ajl_eval" --scenario "$scenario" --methods aucb,aucb_inf,rm,ris --trials "${AJL_TRIALS:-4}" \
    --iterations "${AJL_ITERATIONS:-30}" --profile "${AJL_PROFILE:-best}" --seed 1 --jobs "$(nproc)" --out "$out"
  echo
  cat "$out/table.md"
  echo
  cat "$out/timing.md"
  echo "main_job: results in $out (iterations.csv, summary.csv, table.md, timing.md, figures)"
else
  echo "main_job: $bin/ajl_eval not built; showing the map summary instead" >&2
  "$bin/ajl_map_info" --scenario "$scenario" --png-grid "$out/grid.png" --png-heights "$out/heights.png"
fi
