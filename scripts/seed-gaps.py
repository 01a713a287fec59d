#!/usr/bin/env python3
"""Fixed-minus-float gaps over the seeds of scripts/benchmark-accuracy.sh.

Reads OUT_DIR/{occluded,dark}/eval-sSEED.txt (the tables of `grip eval --results FIXED --results
FLOAT`), prints per setting and seed both engines' ADD(-S) AUC, ADD-S AUC and share under 2 cm
ADD-S, and the mean, standard deviation and standard error of the gaps per setting and over all runs.
Usage: scripts/seed-gaps.py OUT_DIR
"""
import glob
import os
import re
import statistics
import sys


def all_row(path):
    """The 'all' row of one eval table: per results file (AUC ADD(-S), AUC ADD-S, <2cm ADD-S)."""
    with open(path) as f:
        for line in f:
            if re.match(r"all\s+\d+\s+\|", line):
                groups = line.split("|")[1:]
                vals = []
                for g in groups:
                    cols = g.split()
                    if len(cols) != 4:
                        sys.exit(f"{path}: the 'all' row has {len(cols)} columns per file, not 4 "
                                 "(an eval table from before the ADD-S AUC column?)")
                    vals.append((float(cols[0]), float(cols[1]), float(cols[2].rstrip("%"))))
                if len(vals) != 2:
                    sys.exit(f"{path}: {len(vals)} results files, not 2 (fixed, float)")
                return vals
    sys.exit(f"{path}: no 'all' row")


def spread(xs):
    """Mean, standard deviation and standard error of the mean (None where undefined)."""
    m = statistics.mean(xs)
    if len(xs) < 2:
        return m, None, None
    sd = statistics.stdev(xs)
    return m, sd, sd / len(xs) ** 0.5


def fmt(x):
    return "" if x is None else f"{x:.2f}"


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    gaps = {"ADD(-S)": [], "ADD-S": []}
    if not glob.glob(os.path.join(out, "*", "eval-s*.txt")):
        sys.exit(f"{out}: no */eval-s*.txt")
    print("| setting | seed | fixed AUC ADD(-S) | float AUC ADD(-S) | gap | fixed AUC ADD-S "
          "| float AUC ADD-S | gap | fixed < 2 cm | float < 2 cm |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    summary = []
    for preset in ("occluded", "dark"):
        files = glob.glob(os.path.join(out, preset, "eval-s*.txt"))
        seeds = sorted(int(re.search(r"eval-s(\d+)\.txt$", f).group(1)) for f in files)
        if not seeds:
            continue
        g1, g2 = [], []
        for s in seeds:
            (fa, fs, fn), (la, ls, ln) = all_row(os.path.join(out, preset, f"eval-s{s}.txt"))
            g1.append(fa - la)
            g2.append(fs - ls)
            print(f"| {preset} | {s} | {fa:.2f} | {la:.2f} | {fa - la:+.2f} | {fs:.2f} | {ls:.2f} "
                  f"| {fs - ls:+.2f} | {fn:.1f}% | {ln:.1f}% |")
        gaps["ADD(-S)"] += g1
        gaps["ADD-S"] += g2
        summary.append((f"{preset} ({len(seeds)} seeds)", g1, g2))
    if not summary:
        sys.exit(f"{out}: no occluded/ or dark/ eval-s*.txt")
    summary.append((f"all ({len(gaps['ADD(-S)'])} runs)", gaps["ADD(-S)"], gaps["ADD-S"]))
    print()
    print("| runs | ADD(-S) gap: mean | SD | SE | ADD-S gap: mean | SD | SE |")
    print("|---|---|---|---|---|---|---|")
    for name, g1, g2 in summary:
        m1, s1, e1 = spread(g1)
        m2, s2, e2 = spread(g2)
        print(f"| {name} | {m1:+.2f} | {fmt(s1)} | {fmt(e1)} | {m2:+.2f} | {fmt(s2)} | {fmt(e2)} |")


main()
