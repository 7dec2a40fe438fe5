#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Check that development areas share no area with the bundled scenarios (nor with each other).

usage: check_devmaps.py [--maps DIR] < LIST

LIST has one development scenario per line: `scene name x0 y0 x1 y1 [jammer_x jammer_y]` (scripts/make_devmaps.sh
--list). The bundled areas come from DIR/*/scenario.yaml (grid origin, size, resolution) and the Sionna scene
named in its `source` line ("scene munich, ..."). Areas of different scenes never overlap. Exit 0 when every
area is disjoint, 1 when some overlap (each pair printed), 2 on malformed input.
"""
import argparse
import glob
import os
import re
import sys

try:
    import yaml
except ImportError:
    print("check_devmaps: needs PyYAML (Debian: python3-yaml, in scripts/debian-packages.txt)", file=sys.stderr)
    sys.exit(2)


def bundled_areas(maps_dir):
    """(scene, name, x0, y0, x1, y1) of every DIR/*/scenario.yaml."""
    areas = []
    paths = sorted(glob.glob(os.path.join(maps_dir, "*", "scenario.yaml")))
    if not paths:
        print(f"check_devmaps: no {maps_dir}/*/scenario.yaml", file=sys.stderr)
        sys.exit(2)
    for path in paths:
        try:
            with open(path) as f:
                doc = yaml.safe_load(f)
            grid = doc["grid"]
            ox, oy = (float(v) for v in grid["origin"])
            nx, ny = (int(v) for v in grid["size"])
            res = float(grid["resolution"])
            source = str(doc.get("source", ""))
        except (OSError, yaml.YAMLError, KeyError, TypeError, ValueError) as err:
            print(f"check_devmaps: {path}: cannot read grid origin/size/resolution ({err})", file=sys.stderr)
            sys.exit(2)
        m = re.search(r"\bscene ([\w.\-/]+)", source)
        if not m:
            print(f"check_devmaps: {path}: `source` names no Sionna scene (\"scene NAME, ...\")", file=sys.stderr)
            sys.exit(2)
        name = doc.get("name") or os.path.basename(os.path.dirname(path))
        areas.append((m.group(1).rstrip(","), name, ox, oy, ox + nx * res, oy + ny * res))
    return areas


def dev_areas(lines):
    """(scene, name, x0, y0, x1, y1) of every non-empty, non-comment line; jammer inside the area."""
    areas = []
    for k, line in enumerate(lines, 1):
        f = line.split()
        if not f or f[0].startswith("#"):
            continue
        try:
            if len(f) not in (6, 8):
                raise ValueError(f"{len(f)} fields")
            x0, y0, x1, y1 = (float(v) for v in f[2:6])
            if not (x0 < x1 and y0 < y1):
                raise ValueError("need x0 < x1 and y0 < y1")
            if len(f) == 8:
                jx, jy = float(f[6]), float(f[7])
                if not (x0 < jx < x1 and y0 < jy < y1):
                    raise ValueError(f"jammer ({jx:g}, {jy:g}) outside the area")
        except ValueError as err:
            print(f"check_devmaps: input line {k} '{line.strip()}': want 'scene name x0 y0 x1 y1 [jx jy]' ({err})",
                  file=sys.stderr)
            sys.exit(2)
        areas.append((f[0], f[1], x0, y0, x1, y1))
    return areas


def overlap(a, b):
    """Shared area [m^2] of two (scene, name, x0, y0, x1, y1) rectangles; 0 for different scenes or edges only."""
    if a[0] != b[0]:
        return 0.0
    w = min(a[4], b[4]) - max(a[2], b[2])
    h = min(a[5], b[5]) - max(a[3], b[3])
    return w * h if w > 0 and h > 0 else 0.0


def main(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--maps", default="maps", help="directory of the bundled scenarios (default maps)")
    args = p.parse_args(argv)
    bundled = bundled_areas(args.maps)
    dev = dev_areas(sys.stdin.readlines())
    if not dev:
        print("check_devmaps: no development area on stdin", file=sys.stderr)
        return 2
    bad = []
    for i, d in enumerate(dev):
        bad += [(d, b, "bundled") for b in bundled if overlap(d, b) > 0]
        bad += [(d, e, "development") for e in dev[i + 1:] if overlap(d, e) > 0]
    for d, b, kind in bad:
        print(f"OVERLAP: {d[1]} ({d[0]} x {d[2]:g}..{d[4]:g}, y {d[3]:g}..{d[5]:g}) shares {overlap(d, b):.0f} m^2 with "
              f"{kind} {b[1]} (x {b[2]:g}..{b[4]:g}, y {b[3]:g}..{b[5]:g})")
    scenes = sorted({b[0] for b in bundled})
    print(f"check_devmaps: {len(dev)} development areas against {len(bundled)} bundled ones "
          f"({', '.join(scenes)}): {len(bad)} overlaps")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
