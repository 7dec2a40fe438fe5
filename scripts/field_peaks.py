#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Local maxima of a scenario's true field: how far multipath lobes and weaker jammers lie above the free-space
envelope of a stronger jammer, and their prominence (docs/LOCALIZATION.md, "Several jammers").

usage: field_peaks.py [--r0 M ...] [--margin DB] SCENARIO_DIR ...

Per scenario: the local maxima of field.csv over its free (non-NaN) cells (8-neighbours) at least --margin dB
(10) above the floor; those more than 4 m from every jammer are "lobes". Each jammer's peak is the highest cell
within 2 cells of it. For each --r0 (1, 2, 3 m): the largest margin of a lobe above the envelope
y_s - 20 log10(max(d, r0) / r0) of the jammers' peaks (the highest over jammers), and each weaker jammer's margin
above the envelope of the stronger (or equal) ones. Prominence: height over the highest saddle to a higher peak
(flooding, 8-neighbours). Reads the scenario only; needs numpy and PyYAML (scripts/debian-packages.txt).
"""
import argparse
import math
import os
import sys

import numpy as np
import yaml


def load(d):
    s = yaml.safe_load(open(os.path.join(d, "scenario.yaml")))
    res = s["grid"]["resolution"]
    ox, oy = s["grid"]["origin"]
    nx, ny = s["grid"]["size"]
    a = np.genfromtxt(os.path.join(d, "field.csv"), delimiter=",", skip_header=1)
    f = np.full((nx, ny), np.nan)
    f[np.floor((a[:, 0] - ox) / res).astype(int), np.floor((a[:, 1] - oy) / res).astype(int)] = a[:, 2]
    jammers = [(j["position"][0], j["position"][1]) for j in s.get("jammers", [])]
    if "jammer" in s:
        jammers.append((s["jammer"]["position"][0], s["jammer"]["position"][1]))
    return f, res, ox, oy, jammers, s["measurement"].get("floor_dbm", -math.inf)


def neighbours(i, j, nx, ny):
    for di in (-1, 0, 1):
        for dj in (-1, 0, 1):
            if (di or dj) and 0 <= i + di < nx and 0 <= j + dj < ny:
                yield i + di, j + dj


def prominences(f):
    """{peak cell: prominence} of every peak that merges into a higher one."""
    nx, ny = f.shape
    cells = sorted(((f[i, j], i, j) for i in range(nx) for j in range(ny) if np.isfinite(f[i, j])), key=lambda t: -t[0])
    parent, peak, prom = {}, {}, {}

    def root(k):
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    for v, i, j in cells:
        k = (i, j)
        roots = {root(n) for n in neighbours(i, j, nx, ny) if n in parent}
        if not roots:
            parent[k] = k
            peak[k] = k
            continue
        best = max(roots, key=lambda r: f[peak[r]])
        for r in roots - {best}:
            prom[peak[r]] = f[peak[r]] - v
            parent[r] = best
        parent[k] = best
    return prom


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenarios", nargs="+")
    ap.add_argument("--r0", type=float, action="append", help="envelope reference distances [m] (1, 2, 3)")
    ap.add_argument("--margin", type=float, default=10.0, help="maxima at least this far above the floor [dB]")
    a = ap.parse_args(argv[1:])
    for d in a.scenarios:
        f, res, ox, oy, jammers, floor = load(d)
        if not jammers:
            print(f"{os.path.basename(d.rstrip('/'))}: no jammer")
            continue
        nx, ny = f.shape
        cx = lambda i: ox + (i + 0.5) * res  # noqa: E731
        cy = lambda j: oy + (j + 0.5) * res  # noqa: E731
        maxima = []
        for i in range(nx):
            for j in range(ny):
                v = f[i, j]
                if np.isfinite(v) and v >= floor + a.margin and np.nanmax(f[max(0, i - 1):i + 2, max(0, j - 1):j + 2]) <= v:
                    maxima.append((v, cx(i), cy(j), (i, j)))
        peaks = []
        for x, y in jammers:
            ci, cj = int((x - ox) // res), int((y - oy) // res)
            best = max(((f[i, j], cx(i), cy(j)) for i in range(max(0, ci - 2), min(nx, ci + 3))
                        for j in range(max(0, cj - 2), min(ny, cj + 3)) if np.isfinite(f[i, j])), default=None)
            peaks.append(best)
        peaks = [p for p in peaks if p is not None]
        lobes = [m for m in maxima if min(math.hypot(m[1] - x, m[2] - y) for x, y in jammers) > 4.0]
        name = os.path.basename(d.rstrip("/"))
        print(f"{name}: {len(jammers)} jammers, peaks {[round(p[0], 1) for p in peaks]} dBm; {len(maxima)} local "
              f"maxima >= floor + {a.margin:g} dB, {len(lobes)} more than 4 m from every jammer")
        for r0 in a.r0 or [1.0, 2.0, 3.0]:
            env = lambda x, y, srcs: max(s[0] - 20 * math.log10(max(math.hypot(x - s[1], y - s[2]), r0) / r0)  # noqa: E731
                                         for s in srcs)
            lobe_margin = [m[0] - env(m[1], m[2], peaks) for m in lobes]
            weaker = []
            for k, p in enumerate(peaks):
                stronger = [q for kk, q in enumerate(peaks) if kk != k and (q[0] > p[0] or (q[0] == p[0] and kk < k))]
                if stronger:
                    weaker.append(round(p[0] - env(p[1], p[2], stronger), 1))
            print(f"  r0 {r0:g} m: largest lobe margin above the envelope {max(lobe_margin):.1f} dB "
                  f"({sum(1 for m in lobe_margin if m > 0)} lobes above it); weaker jammers' margins {weaker} dB")
        prom = prominences(f)
        lobe_cells = {m[3] for m in lobes}
        lp = sorted((prom[c] for c in lobe_cells if c in prom), reverse=True)
        jp = sorted(round(prom[m[3]], 1) for m in maxima if m[3] not in lobe_cells and m[3] in prom)
        print(f"  prominence of the lobes: >= 3 dB {sum(1 for p in lp if p >= 3)}, >= 10 dB "
              f"{sum(1 for p in lp if p >= 10)}, largest {lp[0]:.1f} dB; of the jammers' peaks (the highest has none) "
              f"{jp} dB")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
