#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""What a team of robots buys: ajl_eval runs with --robots N against a one-robot reference on the same seeds.

usage: team_table.py METHOD REF_LABEL=DIR LABEL=DIR [LABEL=DIR ...] [--level M] [--readings LIST]

Per scenario and run (paired trials: those present in every run): the first iteration at which the median BOE
over trials is at most --level metres (2 m) and its ratio to the reference's (the goal of a team of 3: <= 0.45), the
readings and the median longest-robot distance (path_max_m, the elapsed-time proxy) by then, the mean over trials
of each trial's own first iteration with BOE <= --level (iterations + 1 when never; less noisy than the median
curve's), and the median BOE at equal numbers of readings (--readings, default 95,155,215,275: the first iteration with at least that many
n_samples), and "area at equal readings": the mean of the median BOE over reading counts 41, 47, ... up to the
fewest readings any run ends with (each at the run's first iteration with at least that many). Markdown on stdout.
"""
import argparse
import csv
import math
import sys
from collections import defaultdict

from ablation_table import quantile


def load(path, method):
    rows = defaultdict(dict)  # scenario -> (trial, iteration) -> row
    robots = None
    for r in csv.DictReader(open(path + "/iterations.csv")):
        if r["method"] == method:
            rows[r["scenario"]][(int(r["trial"]), int(r["iteration"]))] = r
            robots = r.get("robots", "1")
    return rows, robots


def median_at(rows, trials, it, col):
    return quantile([float(rows[(t, it)][col]) for t in trials], 0.5)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
                                 usage=argparse.SUPPRESS)
    ap.add_argument("args", nargs="+", help="METHOD REF_LABEL=DIR LABEL=DIR ...")
    ap.add_argument("--level", type=float, default=2.0, help="BOE level of the first-iteration column [2 m]")
    ap.add_argument("--readings", default="95,155,215,275", help="n_samples at which to compare the median BOE")
    a = ap.parse_args(argv)
    if len(a.args) < 3:
        ap.error("need METHOD REF_LABEL=DIR LABEL=DIR")
    method = a.args[0]
    runs = []
    for spec in a.args[1:]:
        label, path = spec.split("=", 1)
        rows, robots = load(path, method)
        if not rows:
            sys.exit(f"team_table.py: no rows of method {method} in {path}")
        runs.append((label, rows, robots))
    readings = [int(x) for x in a.readings.split(",")]
    for scenario in sorted(runs[0][1]):
        trials = None
        for _, rows, _ in runs:
            ts = {t for (t, it) in rows.get(scenario, {})}
            trials = ts if trials is None else trials & ts
        trials = sorted(trials)
        print(f"\n**{scenario}** ({method}, {len(trials)} paired trials)\n")
        print(f"| run | robots | iteration median BOE <= {a.level:g} m | ratio to {runs[0][0]} | readings then | "
              "longest path then [m] | mean first iteration per trial | " + " | ".join(f"BOE @{n} readings" for n in readings) +
              " | area at equal readings |")
        print("|---|---|---|---|---|---|---|" + "---|" * (len(readings) + 1))
        last = min(max(float(r["n_samples"]) for r in all_rows[scenario].values()) for _, all_rows, _ in runs)
        ref_first = None
        for k, (label, all_rows, robots) in enumerate(runs):
            rows = all_rows[scenario]
            iterations = sorted({it for (t, it) in rows if t == trials[0]})
            first = next((it for it in iterations if median_at(rows, trials, it, "boe_m") <= a.level), None)
            if k == 0:
                ref_first = first
            ratio = f"{first / ref_first:.2f}" if first is not None and ref_first else "–"
            then = (f"{median_at(rows, trials, first, 'n_samples'):.0f} | "
                    f"{median_at(rows, trials, first, 'path_max_m' if 'path_max_m' in rows[(trials[0], 0)] else 'path_m'):.0f}"
                    if first is not None else "– | –")
            per_trial = []
            for t in trials:
                hit = next((it for it in iterations if float(rows[(t, it)]["boe_m"]) <= a.level), iterations[-1] + 1)
                per_trial.append(hit)
            mean_first = sum(per_trial) / len(per_trial)
            at = []
            for n in readings:
                it = next((i for i in iterations if float(rows[(trials[0], i)]["n_samples"]) >= n), None)
                at.append(f"{median_at(rows, trials, it, 'boe_m'):.1f}" if it is not None else "–")
            area = []
            for n in range(41, int(last) + 1, 6):
                it = next((i for i in iterations if float(rows[(trials[0], i)]["n_samples"]) >= n), None)
                if it is not None:
                    area.append(median_at(rows, trials, it, "boe_m"))
            print(f"| {label} | {robots} | {first if first is not None else '> ' + str(iterations[-1])} | {ratio} | "
                  f"{then} | {mean_first:.1f} | " + " | ".join(at) + f" | {sum(area) / len(area):.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
