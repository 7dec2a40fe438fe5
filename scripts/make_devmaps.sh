#!/bin/bash
# SPDX-License-Identifier: BSD-3-Clause
# The development scenarios the best profile's settings are chosen on (docs/RESULTS.md, "Selection protocol"):
# ray traced like the bundled maps, with 3e7 rays, into OUT (default /work/devmaps2); 30-60 s each on 2 cores.
# Not bundled, and sharing no area with any bundled scenario of the same Sionna scene (checked before tracing),
# so that the bundled maps stay report scenarios on which no choice is made.
# usage: scripts/make_devmaps.sh [OUT]   trace (needs scripts/make_scenario.py --setup-venv and Debian's libllvm19)
#        scripts/make_devmaps.sh --check  only check the areas against maps/*/scenario.yaml (exit 1 on overlap)
#        scripts/make_devmaps.sh --list   print the list below
set -euo pipefail
cd "$(dirname "$0")/.."
# scene name x0 y0 x1 y1 jammer_x jammer_y. florence_south and sf_hills are the previous set's (they shared no
# area with a bundled map); the other jammers are seeded draws among street cells (4-10 m from a building, in F,
# >= 60 m from the edge), moved to the nearest even coordinates.
DEVMAPS="\
florence      florence_south  -300 -450  100  -50     0 -212
florence      florence_north  -150   50  250  450    64  214
san_francisco sf_hills        -100 -350  300   50   150 -165
san_francisco sf_north        -150   60  250  460   132  248
munich        munich_far_east  260 -250  620  150   490  -80
munich        munich_west     -770 -250 -460  150  -596  -30
etoile        etoile_far_east   84 -116  404  284   144   90"
check() { printf '%s\n' "$DEVMAPS" | python3 scripts/check_devmaps.py --maps maps; }
case "${1:-}" in
  --check) check; exit ;;
  --list) printf '%s\n' "$DEVMAPS"; exit ;;
  -*) echo "make_devmaps.sh: unknown option '$1' (known: --check, --list)" >&2; exit 2 ;;
esac
OUT=${1:-/work/devmaps2}
check
printf '%s\n' "$DEVMAPS" | while read -r scene name x0 y0 x1 y1 jx jy; do
  scripts/make_scenario.py --scene "$scene" --name "$name" --out "$OUT/$name" --area "$x0" "$y0" "$x1" "$y1" \
    --jammer "$jx" "$jy" --samples 3e7 --seed 1 </dev/null
done
