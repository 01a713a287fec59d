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
    # every table is read before anything is printed, so a bad one leaves no half-printed output
    runs = {}  # setting -> [(seed, fixed figures, float figures)]
    for preset in ("occluded", "dark"):
        files = glob.glob(os.path.join(out, preset, "eval-s*.txt"))
        seeds = sorted(int(re.search(r"eval-s(\d+)\.txt$", f).group(1)) for f in files)
        rows = [(s, *all_row(os.path.join(out, preset, f"eval-s{s}.txt"))) for s in seeds]
        if rows:
            runs[preset] = rows
    if not runs:
        sys.exit(f"{out}: no occluded/eval-s*.txt or dark/eval-s*.txt")
    print("| setting | seed | fixed AUC ADD(-S) | float AUC ADD(-S) | gap | fixed AUC ADD-S "
          "| float AUC ADD-S | gap | fixed < 2 cm | float < 2 cm |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for preset, rows in runs.items():
        for s, (fa, fs, fn), (la, ls, ln) in rows:
            print(f"| {preset} | {s} | {fa:.2f} | {la:.2f} | {fa - la:+.2f} | {fs:.2f} | {ls:.2f} "
                  f"| {fs - ls:+.2f} | {fn:.1f}% | {ln:.1f}% |")
    # per setting and over all runs: the gaps of the ADD(-S) AUC and of the ADD-S AUC
    summary = [(f"{p} ({len(rows)} seeds)", rows) for p, rows in runs.items()]
    every = [r for rows in runs.values() for r in rows]
    summary.append((f"all ({len(every)} runs)", every))
    print()
    print("| runs | ADD(-S) gap: mean | SD | SE | ADD-S gap: mean | SD | SE |")
    print("|---|---|---|---|---|---|---|")
    for name, rows in summary:
        m1, s1, e1 = spread([f[0] - l[0] for _, f, l in rows])
        m2, s2, e2 = spread([f[1] - l[1] for _, f, l in rows])
        print(f"| {name} | {m1:+.2f} | {fmt(s1)} | {fmt(e1)} | {m2:+.2f} | {fmt(s2)} | {fmt(e2)} |")

main()
