#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Ablation / comparison table from several ajl_eval runs on the same seeds.

usage: ablation_table.py METHOD TRIALS LABEL=DIR [LABEL=DIR ...]

For each run, the BOE and SME (median [q25-q75], max) of METHOD at iterations 30 and 80 over trials 0..TRIALS-1
(the same trials in every run: the trial seed fixes start cell, D0 and noise), per scenario. Markdown on stdout.
"""
import csv
import math
import sys


def quantile(v, p):
    v = sorted(x for x in v if math.isfinite(x))
    if not v:
        return math.nan
    pos = p * (len(v) - 1)
    lo = int(pos)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (pos - lo) * (v[hi] - v[lo])


def cell(v):
    if not v:
        return "–"
    return f"{quantile(v, .5):.1f} [{quantile(v, .25):.1f}–{quantile(v, .75):.1f}] ≤{max(v):.0f}"


def main(argv):
    if len(argv) < 4:
        print(__doc__)
        return 2
    method, trials = argv[1], int(argv[2])
    runs = [a.split("=", 1) for a in argv[3:]]
    data, scenarios = {}, []
    for label, d in runs:
        for r in csv.DictReader(open(d + "/iterations.csv")):
            if r["method"] != method or int(r["trial"]) >= trials:
                continue
            if r["scenario"] not in scenarios:
                scenarios.append(r["scenario"])
            for m in ("boe_m", "sme_m"):
                data.setdefault((label, r["scenario"], int(r["iteration"]), m), []).append(float(r[m]))
    head = "| run |" + "".join(f" {s} BOE@30 | {s} BOE@80 | {s} SME@80 |" for s in scenarios)
    print(head)
    print("|---|" + "---|---|---|" * len(scenarios))
    for label, _ in runs:
        row = f"| {label} |"
        for s in scenarios:
            row += (f" {cell(data.get((label, s, 30, 'boe_m'), []))} | {cell(data.get((label, s, 80, 'boe_m'), []))} |"
                    f" {cell(data.get((label, s, 80, 'sme_m'), []))} |")
        print(row)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
