#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Write a synthetic ajl-scenario/1 city of box buildings (benchmark input, not committed data).

The output directory gets buildings.ply (closed boxes, map frame, z up), heights.csv (the same boxes sampled
at the cell centres) and three scenario files over the same grid:
  scenario.yaml     heights.csv + buildings.ply (heights define the obstacles, the mesh the OctoMap)
  mesh_only.yaml    buildings.ply only (obstacles come from projecting the voxelised mesh)
  heights_only.yaml heights.csv only
Every fifth building is a ring around a closed courtyard. Boxes are aligned to the grid so that mesh and
heights describe the same geometry. Same seed, same city.
"""
import argparse
import os
import random


def make_boxes(rng, size_m, res, count):
    boxes = []  # (x0, y0, x1, y1, height)
    cells = int(size_m / res)
    for b in range(count):
        w = rng.randint(5, 20) * res
        d = rng.randint(5, 20) * res
        x0 = rng.randint(2, cells - 2 - int(w / res)) * res
        y0 = rng.randint(2, cells - 2 - int(d / res)) * res
        h = round(rng.uniform(6.0, 60.0), 1)
        if b % 5 == 4 and w >= 8 * res and d >= 8 * res:
            t = 2 * res  # ring of wall thickness t around a courtyard
            boxes += [(x0, y0, x0 + w, y0 + t, h), (x0, y0 + d - t, x0 + w, y0 + d, h),
                      (x0, y0 + t, x0 + t, y0 + d - t, h), (x0 + w - t, y0 + t, x0 + w, y0 + d - t, h)]
        else:
            boxes.append((x0, y0, x0 + w, y0 + d, h))
    return boxes


def write_ply(path, boxes):
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
                "element face %d\nproperty list uchar int vertex_indices\nend_header\n" % (8 * len(boxes),
                                                                                           12 * len(boxes)))
        for x0, y0, x1, y1, h in boxes:
            for k in range(8):
                f.write("%g %g %g\n" % (x1 if k & 1 else x0, y1 if k & 2 else y0, h if k & 4 else 0.0))
        for n in range(len(boxes)):
            o = 8 * n
            for q in quads:
                f.write("3 %d %d %d\n3 %d %d %d\n" % (o + q[0], o + q[1], o + q[2], o + q[0], o + q[2], o + q[3]))


def write_heights(path, boxes, size_m, res):
    n = int(size_m / res)
    h = [0.0] * (n * n)
    for x0, y0, x1, y1, hb in boxes:
        for j in range(int(y0 / res), int(y1 / res)):
            for i in range(int(x0 / res), int(x1 / res)):
                h[j * n + i] = max(h[j * n + i], hb)
    with open(path, "w") as f:
        f.write("x,y,height_m\n")
        for j in range(n):
            y = (j + 0.5) * res
            f.write("".join("%g,%g,%g\n" % ((i + 0.5) * res, y, h[j * n + i]) for i in range(n)))


def write_yaml(path, name, size_m, res, extra):
    n = int(size_m / res)
    with open(path, "w") as f:
        f.write("format: ajl-scenario/1\nname: %s\nframe_id: map\ngrid:\n  resolution: %g\n  origin: [0.0, 0.0]\n"
                "  size: [%d, %d]\n%s"
                "jammer:\n  position: [%g, %g, 1.5]\n  tx_power_dbm: 30.0\n  frequency_hz: 1575.42e6\n"
                "measurement:\n  receiver_height: 1.5\n  noise_variance: 2.5\n"
                "source: \"make_synthetic_city.py box city\"\n" % (name, res, n, n, extra, size_m / 2 + 1,
                                                                    size_m / 2 + 1))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="/tmp/ajl_city500")
    ap.add_argument("--size", type=float, default=500.0, help="side of the square area [m]")
    ap.add_argument("--resolution", type=float, default=2.0, help="[m/cell]")
    ap.add_argument("--buildings", type=int, default=150)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    boxes = make_boxes(random.Random(a.seed), a.size, a.resolution, a.buildings)
    write_ply(os.path.join(a.out, "buildings.ply"), boxes)
    write_heights(os.path.join(a.out, "heights.csv"), boxes, a.size, a.resolution)
    name = os.path.basename(os.path.normpath(a.out))
    write_yaml(os.path.join(a.out, "scenario.yaml"), name, a.size, a.resolution,
               "buildings: buildings.ply\nheights: heights.csv\n")
    write_yaml(os.path.join(a.out, "mesh_only.yaml"), name, a.size, a.resolution, "buildings: buildings.ply\n")
    write_yaml(os.path.join(a.out, "heights_only.yaml"), name, a.size, a.resolution, "heights: heights.csv\n")
    print("wrote %s: %d boxes from %d buildings" % (a.out, len(boxes), a.buildings))


if __name__ == "__main__":
    main()
