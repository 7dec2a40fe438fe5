#!/bin/bash
# SPDX-License-Identifier: BSD-3-Clause
# The held-out development scenarios the best profile's settings were chosen on (docs/RESULTS.md): ray traced
# like the bundled maps, with 3e7 rays, into OUT (default /work/devmaps); ~40 s each on 2 cores. Not bundled:
# keeping them out of maps/ keeps the choice honest (the bundled munich_core / etoile_square are the test set).
# usage: scripts/make_devmaps.sh [OUT]   (needs scripts/make_scenario.py --setup-venv and Debian's libllvm19)
set -euo pipefail
OUT=${1:-/work/devmaps}
cd "$(dirname "$0")/.."
trace() { scripts/make_scenario.py --scene "$1" --name "$2" --out "$OUT/$2" --area $3 --jammer $4 --samples 3e7 --seed 1; }
trace florence      florence_south "-300 -450 100 -50" "0 -212"
trace san_francisco sf_hills       "-100 -350 300 50"  "150 -165"
trace munich        munich_east    "-50 -250 350 150"  "185 -72"
trace etoile        etoile_east    "-20 -150 380 250"  "200 5"
trace florence      florence_duomo "-150 -200 250 200" "30 -55"
trace munich        munich_market  "0 -520 400 -120"   "40 -290"
