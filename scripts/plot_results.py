#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Figures and Table 1 of an ajl_eval run.

usage: plot_results.py OUT [--compare OTHER_OUT LABEL]

Reads OUT/iterations.csv (and OUT/kappa_sweep.csv when present) and writes
  OUT/fig2_boe.png       BOE boxplots per iteration for every method, one panel per scenario, inset = last 30 iterations
  OUT/fig3_kappa.png     median BOE with IQR bars at the sweep iteration vs kappa (only with kappa_sweep.csv)
  OUT/fig_median.png     median BOE and SME (and theta when present) per iteration, with IQR bands
  OUT/fig_multi.png      several jammers: median OSPA with IQR bands, and the share of trials that found every
                         jammer within 3 m (found_3m = n_jammers), per iteration (only when iterations.csv has ospa_m)
and prints Table 1 (markdown, last iteration) on stdout. Needs only python3 + matplotlib (Debian python3-matplotlib).
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

NAMES = {"ris": "RIS", "rm": "RM", "aucb_inf": "A-UCB* (δ=∞)", "aucb": "A-UCB*"}
ORDER = ["ris", "rm", "aucb_inf", "aucb"]
COLORS = {"ris": "tab:orange", "rm": "tab:red", "aucb_inf": "tab:green", "aucb": "tab:blue"}


def num(v):
    try:
        return float(v)
    except ValueError:
        return math.nan


def load(out):
    rows = []
    with open(os.path.join(out, "iterations.csv"), newline="") as f:
        for r in csv.DictReader(f):
            rows.append(r)
    return rows


def quantile(values, q):
    v = sorted(x for x in values if math.isfinite(x))
    if not v:
        return math.nan
    pos = q * (len(v) - 1)
    lo = int(math.floor(pos))
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (pos - lo) * (v[hi] - v[lo])


def group(rows, metric):
    """{scenario: {method: {iteration: [values]}}} in first-appearance order."""
    out = {}
    for r in rows:
        out.setdefault(r["scenario"], {}).setdefault(r["method"], {}).setdefault(int(r["iteration"]), []).append(
            num(r[metric]) if metric in r else math.nan)
    return out


def ordered(methods):
    known = [m for m in ORDER if m in methods]
    return known + [m for m in methods if m not in known]


def fig2(rows, out):
    data = group(rows, "boe_m")
    scen = list(data)
    fig, axes = plt.subplots(len(scen), 1, figsize=(12, 4.2 * len(scen)), squeeze=False)
    for ax, s in zip(axes[:, 0], scen):
        methods = ordered(list(data[s]))
        iters = sorted(data[s][methods[0]])
        width = 0.8 / len(methods)
        for mi, m in enumerate(methods):
            pos = [i + (mi - (len(methods) - 1) / 2) * width for i in iters]
            ax.boxplot([data[s][m].get(i, []) for i in iters], positions=pos, widths=width * 0.9, showfliers=False,
                       patch_artist=True, boxprops=dict(facecolor=COLORS.get(m, "tab:gray"), alpha=0.6),
                       medianprops=dict(color="black", linewidth=0.8), whiskerprops=dict(linewidth=0.6),
                       capprops=dict(linewidth=0.6))
            ax.plot([], [], color=COLORS.get(m, "tab:gray"), linewidth=6, alpha=0.6, label=NAMES.get(m, m))
        step = max(1, len(iters) // 16)
        ax.set_xticks(iters[::step])
        ax.set_xticklabels([str(i) for i in iters[::step]])
        ax.set_xlim(iters[0] - 1, iters[-1] + 1)
        ax.set_xlabel("BO iteration")
        ax.set_ylabel("BOE [m]")
        ax.set_title(s)
        ax.legend(loc="upper right", fontsize=8)
        tail = [i for i in iters if i > iters[-1] - 30]
        if len(tail) > 1:
            ins = ax.inset_axes([0.45, 0.42, 0.33, 0.5])
            for mi, m in enumerate(methods):
                pos = [i + (mi - (len(methods) - 1) / 2) * width for i in tail]
                ins.boxplot([data[s][m].get(i, []) for i in tail], positions=pos, widths=width * 0.9,
                            showfliers=False, patch_artist=True,
                            boxprops=dict(facecolor=COLORS.get(m, "tab:gray"), alpha=0.6),
                            medianprops=dict(color="black", linewidth=0.6), whiskerprops=dict(linewidth=0.5),
                            capprops=dict(linewidth=0.5))
            ins.set_xticks(tail[::5])
            ins.set_xticklabels([str(i) for i in tail[::5]], fontsize=7)
            ins.tick_params(labelsize=7)
            ins.set_title("last 30 iterations", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig2_boe.png"), dpi=110)
    plt.close(fig)


def fig_median(rows, out):
    metrics = [m for m in ("boe_m", "sme_m", "theta_m") if any(math.isfinite(num(r.get(m, "nan"))) for r in rows)]
    groups = {m: group(rows, m) for m in metrics}
    scen = list(groups["boe_m"])
    fig, axes = plt.subplots(len(scen), len(metrics), figsize=(5 * len(metrics), 3.6 * len(scen)), squeeze=False)
    for si, s in enumerate(scen):
        for mi, metric in enumerate(metrics):
            ax = axes[si, mi]
            for m in ordered(list(groups[metric][s])):
                it = sorted(groups[metric][s][m])
                med = [quantile(groups[metric][s][m][i], 0.5) for i in it]
                if not any(math.isfinite(v) for v in med):
                    continue
                q25 = [quantile(groups[metric][s][m][i], 0.25) for i in it]
                q75 = [quantile(groups[metric][s][m][i], 0.75) for i in it]
                c = COLORS.get(m.split("@")[0], None)
                ax.plot(it, med, label=NAMES.get(m, m), color=c)
                ax.fill_between(it, q25, q75, alpha=0.15, color=c)
            ax.set_title(f"{s}: {metric[:-2].upper() if metric != 'theta_m' else 'θ'} median [IQR]")
            ax.set_xlabel("BO iteration")
            ax.set_ylabel("error [m]")
            ax.set_yscale("symlog", linthresh=5)
            ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig_median.png"), dpi=110)
    plt.close(fig)


def fig_multi(rows, out):
    if not any(math.isfinite(num(r.get("ospa_m", "nan"))) for r in rows):
        return
    ospa = group(rows, "ospa_m")
    found_all = {}
    for r in rows:
        nj, f = num(r.get("n_jammers", "nan")), num(r.get("found_3m", "nan"))
        v = math.nan if not (math.isfinite(nj) and math.isfinite(f)) else float(f == nj)
        found_all.setdefault(r["scenario"], {}).setdefault(r["method"], {}).setdefault(int(r["iteration"]), []).append(v)
    scen = list(ospa)
    fig, axes = plt.subplots(len(scen), 2, figsize=(10, 3.6 * len(scen)), squeeze=False)
    for si, s in enumerate(scen):
        ax, bx = axes[si, 0], axes[si, 1]
        for m in ordered(list(ospa[s])):
            it = sorted(ospa[s][m])
            c = COLORS.get(m.split("@")[0], None)
            ax.plot(it, [quantile(ospa[s][m][i], 0.5) for i in it], label=NAMES.get(m, m), color=c)
            ax.fill_between(it, [quantile(ospa[s][m][i], 0.25) for i in it],
                            [quantile(ospa[s][m][i], 0.75) for i in it], alpha=0.15, color=c)
            share = []
            for i in it:
                v = [x for x in found_all[s][m][i] if math.isfinite(x)]
                share.append(100.0 * sum(v) / len(v) if v else math.nan)
            bx.plot(it, share, label=NAMES.get(m, m), color=c)
        ax.set_title(f"{s}: OSPA (c = 20 m) median [IQR]")
        ax.set_xlabel("BO iteration")
        ax.set_ylabel("OSPA [m]")
        ax.set_ylim(0, 21)
        ax.legend(fontsize=7)
        bx.set_title(f"{s}: every jammer found within 3 m")
        bx.set_xlabel("BO iteration")
        bx.set_ylabel("trials [%]")
        bx.set_ylim(-2, 102)
        bx.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig_multi.png"), dpi=110)
    plt.close(fig)


def fig3(out):
    path = os.path.join(out, "kappa_sweep.csv")
    if not os.path.exists(path):
        return
    data = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            if r["metric"] != "boe_m":
                continue
            data.setdefault((r["scenario"], r["method"]), []).append(
                (float(r["kappa"]), float(r["median"]), float(r["q25"]), float(r["q75"]), r["iteration"]))
    if not data:
        return
    fig, ax = plt.subplots(figsize=(6, 4))
    for (s, m), pts in data.items():
        pts.sort()
        k = [p[0] for p in pts]
        med = [p[1] for p in pts]
        err = [[p[1] - p[2] for p in pts], [p[3] - p[1] for p in pts]]
        ax.errorbar(k, med, yerr=err, marker="o", capsize=3, label=f"{s} {NAMES.get(m, m)}")
        it = pts[0][4]
    ax.set_xscale("log")
    ax.set_xlabel("κ")
    ax.set_ylabel(f"BOE at iteration {it} [m]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig3_kappa.png"), dpi=110)
    plt.close(fig)


def table(rows):
    sme, boe = group(rows, "sme_m"), group(rows, "boe_m")
    scen = list(boe)
    last = max(int(r["iteration"]) for r in rows)
    cell = lambda v: "–" if not v else f"{quantile(v, .5):.1f} [{quantile(v, .25):.1f}–{quantile(v, .75):.1f}]"
    lines = ["| Method | " + " | ".join(f"{s} SME | {s} BOE" for s in scen) + " |",
             "|---|" + "---|---|" * len(scen)]
    methods = ordered(list(boe[scen[0]]))
    for m in methods:
        lines.append(f"| {NAMES.get(m, m)} | " + " | ".join(
            f"{cell(sme[s].get(m, {}).get(last, []))} | {cell(boe[s].get(m, {}).get(last, []))}" for s in scen) + " |")
    return f"Iteration {last}\n\n" + "\n".join(lines)


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) >= 2 else 2
    out = argv[1]
    if not os.path.exists(os.path.join(out, "iterations.csv")):
        print(f"plot_results.py: {out}/iterations.csv not found", file=sys.stderr)
        return 2
    rows = load(out)
    if not rows:
        print(f"plot_results.py: {out}/iterations.csv has no rows", file=sys.stderr)
        return 2
    fig2(rows, out)
    fig_median(rows, out)
    fig_multi(rows, out)
    fig3(out)
    print(table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
