#!/usr/bin/env python3
"""The ablation table of docs/thumbs-to-target.md: steady-state runs of simulate-suite, each with one
feature of issue 21 turned on, against the same suite's default steady sessions and baseline sessions
at the same noise level, paired by target and random-generator seed.

usage: tools/ablation-table.py NOISE BASE_RUNS_TSV NAME=RUNS_TSV...
BASE_RUNS_TSV is a full suite's runs.tsv (both modes); each RUNS_TSV a steady-only run (--modes steady).
"""
import csv, math, statistics, sys

BUDGET = 300.0


def load(path, noise):
    rows = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f, delimiter="\t"):
            if float(r["noise"]) != noise:
                continue
            reached = r["reached"] == "1" and float(r["userSeconds"]) <= BUDGET
            rows[(r["mode"], r["target"], r["rng"])] = (reached, float(r["userSeconds"]) if reached else BUDGET, int(r["steps"]) == 0 and reached)
    return rows


def mcnemar(b, c):
    n, k = b + c, min(b, c)
    if n == 0:
        return 1.0
    return min(1.0, 2 * sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n)


def main():
    noise = float(sys.argv[1])
    base = load(sys.argv[2], noise)
    steady = {k[1:]: v for k, v in base.items() if k[0] == "steady"}
    baseline = {k[1:]: v for k, v in base.items() if k[0] == "baseline"}
    print("| steady with | within 120 user-s | within 300 user-s | of them on the first screen | median user-s | mean user-s | against default steady: only this / only default, McNemar p | baseline ÷ this, mean user-s |")
    print("|---|---|---|---|---|---|---|---|")
    runs = [("defaults", steady)] + [(a.split("=", 1)[0], {k[1:]: v for k, v in load(a.split("=", 1)[1], noise).items() if k[0] == "steady"}) for a in sys.argv[3:]]
    for name, rows in runs:
        keys = sorted(rows)
        n = len(keys)
        within120 = sum(1 for k in keys if rows[k][0] and rows[k][1] <= 120)
        within300 = sum(1 for k in keys if rows[k][0])
        first = sum(1 for k in keys if rows[k][2])
        seconds = [rows[k][1] for k in keys]
        only_this = sum(1 for k in keys if rows[k][0] and not steady[k][0])
        only_default = sum(1 for k in keys if steady[k][0] and not rows[k][0])
        ratio = statistics.mean(baseline[k][1] for k in keys) / statistics.mean(seconds)
        p = mcnemar(only_this, only_default)
        compare = "–" if name == "defaults" else f"{only_this} / {only_default}, {p:.3f}" if p >= 0.001 else f"{only_this} / {only_default}, {p:.1e}"
        print(f"| {name} | {within120}/{n} ({100 * within120 / n:.0f}%) | {within300}/{n} ({100 * within300 / n:.0f}%) | {first} | {statistics.median(seconds):.1f} | {statistics.mean(seconds):.1f} | {compare} | {ratio:.2f} |")


if __name__ == "__main__":
    main()
