#!/bin/bash
# SPDX-License-Identifier: BSD-3-Clause
# The multi-jammer development scenarios the multi-jammer method's settings are chosen on (issue 13; like
# scripts/make_devmaps.sh for one jammer): 2-3 jammers each (one pair within 60 m, one jammer 10 dB weaker) and
# one no-jammer map, ray traced with 3e7 rays per jammer into OUT (default /work/devmaps_multi); 4-6 min each on
# 2 loaded cores. Not bundled, and sharing no area with any bundled scenario of the same Sionna scene (checked before
# tracing), so the bundled multi-jammer maps stay report scenarios on which no choice is made.
# usage: scripts/make_devmaps_multi.sh [OUT]   trace (needs scripts/make_scenario.py --setup-venv, Debian's libllvm19)
#        scripts/make_devmaps_multi.sh --check  only check the areas against maps/*/scenario.yaml (exit 1 on overlap)
#        scripts/make_devmaps_multi.sh --list   print the areas (scene name x0 y0 x1 y1)
set -euo pipefail
cd "$(dirname "$0")/.."
# scene name x0 y0 x1 y1, then the jammer options of scripts/make_scenario.py. Jammers: picked among seeded draws
# of street cells (4-10 m from a building, in F, >= 60 m from the edge); the close pair's second jammer by hand,
# in the piazza north of the octagonal building, 48 m from the first and in its line of sight.
DEVMAPS="\
munich        munich_fe_two           260 -250  620  150  --jammer 343 -141 --jammer 545 -17
florence      florence_piazza_close  -150 -200  250  200  --jammer -53 7 --jammer -5 5
san_francisco sf_three_weak          -100 -350  300   50  --jammer 145 -105 --jammer -15 -187 --jammer 187 -251 \
  --tx-power-dbm 30 --tx-power-dbm 30 --tx-power-dbm 20
munich        munich_west_three      -770 -250 -460  150  --jammer -675 3 --jammer -593 73 --jammer -545 -183
munich        munich_ne_none          260  150  460  350  --no-jammer"
areas() { printf '%s\n' "$DEVMAPS" | awk '{print $1, $2, $3, $4, $5, $6}'; }
check() {
  if [ ! -f scripts/check_devmaps.py ]; then
    echo "make_devmaps_multi.sh: scripts/check_devmaps.py (the area check of scripts/make_devmaps.sh) is missing" >&2
    exit 2
  fi
  areas | python3 scripts/check_devmaps.py --maps maps
}
case "${1:-}" in
  --check) check; exit ;;
  --list) areas; exit ;;
  -*) echo "make_devmaps_multi.sh: unknown option '$1' (known: --check, --list)" >&2; exit 2 ;;
esac
OUT=${1:-/work/devmaps_multi}
check
printf '%s\n' "$DEVMAPS" | while read -r scene name x0 y0 x1 y1 jammers; do
  # shellcheck disable=SC2086  # $jammers is a list of options
  scripts/make_scenario.py --scene "$scene" --name "$name" --out "$OUT/$name" --area "$x0" "$y0" "$x1" "$y1" \
    $jammers --samples 3e7 --seed 1 </dev/null
done
