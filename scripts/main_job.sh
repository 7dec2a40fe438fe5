#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The package's main job, run by `bash scripts/bootstrap.sh run` after the build (devel space sourced):
# a headless run on a bundled scenario. Until the localisation loop lands this is the map summary.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${AJL_BUILD_DIR:-$here/build}/devel/lib/active_jammer_localization"
scenario="${AJL_SCENARIO:-}"
if [ -z "$scenario" ]; then
  for s in munich etoile tiny_canyon; do
    if [ -f "$here/maps/$s/scenario.yaml" ]; then scenario="$here/maps/$s"; break; fi
  done
fi
if [ -z "$scenario" ]; then
  scenario=$(dirname "$(ls "$here"/maps/*/scenario.yaml "$here"/test/data/world/*/scenario.yaml 2>/dev/null | head -n 1)")
fi
[ -f "$scenario/scenario.yaml" ] || { echo "main_job: no bundled scenario found under maps/" >&2; exit 1; }

out="${AJL_OUT:-$here/out/main}"
mkdir -p "$out"
if [ -x "$bin/ajl_eval" ]; then
  "$bin/ajl_eval" --scenario "$scenario" --methods aucb,aucb_inf,rm,ris --trials "${AJL_TRIALS:-4}" \
    --iterations "${AJL_ITERATIONS:-40}" --seed 1 --jobs "$(nproc)" --out "$out"
  [ -f "$out/table.md" ] && cat "$out/table.md"
else
  "$bin/ajl_map_info" --scenario "$scenario" --png-grid "$out/grid.png" --png-heights "$out/heights.png"
fi
