#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Convergence curves of several ajl_eval runs on the same seeds, against a reference run.

usage: compare_runs.py METHOD REF_LABEL=DIR [LABEL=DIR ...] [--trials N] [--metric boe_m|sme_m] [--summary]
       compare_runs.py --exact RUN_A RUN_B

DIR may be DIR1+DIR2+...: runs of the same configuration with different --seed pooled as one (the trials of
the k-th directory are renumbered k * 1000000 + t, so give every label its directories in the same seed order).

For each scenario and run: the metric's median / 75th percentile / max over trials at iterations
0, 10, 20, 30, 40, 60, 80 (those present; --at LIST for others), the mean of the median curve over all iterations (lower = faster),
and how many iterations have a median (q75) above the reference's by more than 0.05 m. Only trials present in
every run are used, so the comparison is paired (the trial seed fixes start cell, D0 and noise).
--summary: one row per run instead, with per scenario "mean of the median curve / median at 30 / q75 at the last
iteration", and the number of trials still more than 10 m off at the last iteration (all scenarios).
Markdown on stdout.
--exact: the row-for-row check of a change that must not change results: every cell of RUN_A's and RUN_B's
iterations.csv (directories or the files) that is not a timing (wall_ms, *_ms), rows matched by (scenario,
method, trial, iteration). Prints the first differences and "differing cells: N"; exit status 1 when N > 0.
"""
import argparse
import csv
import os
import sys
from collections import defaultdict

from ablation_table import quantile

MARKS = (0, 10, 20, 30, 40, 60, 80)


def load(paths, method, metric):
    runs = defaultdict(dict)  # scenario -> (trial, iteration) -> value
    for k, path in enumerate(paths.split("+")):
        for r in csv.DictReader(open(path + "/iterations.csv")):
            if r["method"] == method:
                runs[r["scenario"]][(k * 1000000 + int(r["trial"]), int(r["iteration"]))] = float(r[metric])
    return runs


def curves(values, trials, iterations):
    out = {}
    for it in iterations:
        v = [values[(t, it)] for t in trials]
        out[it] = (quantile(v, 0.5), quantile(v, 0.75), max(v))
    return out


def iterations_csv(run):
    return os.path.join(run, "iterations.csv") if os.path.isdir(run) else run


def exact_diff(run_a, run_b, shown=20):
    """Number of differing non-timing cells between two runs (a row present in one run only counts as one)."""
    def rows(run):
        with open(iterations_csv(run), newline="") as f:
            reader = csv.DictReader(f)
            return reader.fieldnames, list(reader)

    ha, a = rows(run_a)
    hb, b = rows(run_b)
    cols = [c for c in ha if c in hb and not c.endswith("_ms")]
    key = lambda r: (r["scenario"], r["method"], r["trial"], r["iteration"])  # noqa: E731
    da, db = {key(r): r for r in a}, {key(r): r for r in b}
    diff = 0
    for k in sorted(set(da) | set(db)):
        if k not in da or k not in db:
            diff += 1
            if diff <= shown:
                print("only in", "A" if k in da else "B", k)
            continue
        for c in cols:
            if da[k][c] != db[k][c]:
                diff += 1
                if diff <= shown:
                    print(k, c, da[k][c], "->", db[k][c])
    print(f"{len(da)} vs {len(db)} rows, columns compared: {','.join(cols)}; "
          f"columns only in A: {[c for c in ha if c not in hb]}; columns only in B: {[c for c in hb if c not in ha]}; "
          f"differing cells: {diff}")
    return diff


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
                                 usage=argparse.SUPPRESS)
    ap.add_argument("args", nargs="*", help="METHOD REF_LABEL=DIR [LABEL=DIR ...]")
    ap.add_argument("--trials", type=int, default=None, help="use the first N paired trials")
    ap.add_argument("--metric", default="boe_m", help="iterations.csv column [boe_m]")
    ap.add_argument("--at", default=",".join(str(m) for m in MARKS),
                    help="comma list of the iterations shown [%(default)s]")
    ap.add_argument("--summary", action="store_true", help="one row per run")
    ap.add_argument("--exact", nargs=2, metavar=("RUN_A", "RUN_B"), help="row-for-row check of non-timing columns")
    opts = ap.parse_args(argv[1:])
    if opts.exact:
        return 1 if exact_diff(*opts.exact) else 0
    if len(opts.args) < 2:
        ap.error("need METHOD and at least one LABEL=DIR (or --exact RUN_A RUN_B)")
    args, trials_limit, metric, summary = opts.args, opts.trials, opts.metric, opts.summary
    try:
        at = [int(m) for m in opts.at.split(",") if m.strip()]
    except ValueError:
        ap.error("--at: expected a comma list of iterations, got '%s'" % opts.at)
    method = args[0]
    runs = [(label, load(d, method, metric)) for label, d in (a.rsplit("=", 1) for a in args[1:])]
    scenarios = sorted(set.intersection(*(set(r) for _, r in runs)))
    table = {}  # (label, scenario) -> (mean median, median@30, q75@80)
    for s in scenarios:
        keys = set.intersection(*(set(r[s]) for _, r in runs))
        trials = sorted({t for t, _ in keys})
        if trials_limit is not None:
            trials = trials[:trials_limit]
        iterations = sorted({it for _, it in keys})
        trials = [t for t in trials if all((t, it) in keys for it in iterations)]
        if not trials:
            continue
        marks = [m for m in at if m in iterations]
        for label, r in runs:
            c = curves(r[s], trials, iterations)
            last = iterations[-1]
            fails = sum(1 for t in trials if r[s][(t, last)] > 10.0)
            table[(label, s)] = (sum(c[it][0] for it in iterations) / len(iterations),
                                 c[min(30, last)][0], c[last][1], fails)
        if summary:
            continue
        print(f"\n### {s}: {method} {metric}, {len(trials)} paired trials (median / q75 / max)\n")
        print("| run | " + " | ".join(f"it {m}" for m in marks) + " | mean median | iters median worse | iters q75 worse |")
        print("|---|" + "---|" * (len(marks) + 3))
        ref = curves(runs[0][1][s], trials, iterations)
        for label, r in runs:
            c = curves(r[s], trials, iterations)
            worse_med = sum(1 for it in iterations if c[it][0] > ref[it][0] + 0.05)
            worse_q75 = sum(1 for it in iterations if c[it][1] > ref[it][1] + 0.05)
            mean_med = sum(c[it][0] for it in iterations) / len(iterations)
            cells = " | ".join(f"{c[m][0]:.1f} / {c[m][1]:.1f} / {c[m][2]:.0f}" for m in marks)
            print(f"| {label} | {cells} | {mean_med:.2f} | {worse_med} | {worse_q75} |")
    if summary:
        print(f"\n{method} {metric}: mean of the median curve / median at 30 / q75 at the last iteration\n")
        print("| run | " + " | ".join(scenarios) + " | mean of the mean medians | trials > 10 m at the end |")
        print("|---|" + "---|" * (len(scenarios) + 2))
        for label, _ in runs:
            vals = [table[(label, s)] for s in scenarios if (label, s) in table]
            cells = " | ".join(f"{a:.2f} / {b:.1f} / {c:.1f}" for a, b, c, _ in vals)
            print(f"| {label} | {cells} | {sum(v[0] for v in vals) / len(vals):.2f} | {sum(v[3] for v in vals)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
