#!/usr/bin/env python3
"""Paired comparison of schedules in `ninety eval --json` files.

For each pair (A, B) over the (mesh, seed) runs both were evaluated on:
the runs only A solves and only B solves, the exact two-sided sign test on
those discordant runs (binomial, p = 1/2), and the mean paired difference in
obtuse triangles left (B minus A) with its standard error. Also the summary
table of docs/rl.md (solved, mean obtuse left, attempts, passes, seconds).

Usage: bench/rl_paired.py EVAL.json [EVAL.json...] --against fixed,random [--label OLD=NEW ...]
Schedules are named as in the JSON (the policy file's stem); several files
are merged, so a policy evaluated later can be paired with the baselines.
"""
import argparse
import json
import math
import sys


def sign_test(a, b):
    """Two-sided exact sign test: P(at least as lopsided as a:b | p = 1/2)."""
    n, k = a + b, min(a, b)
    if n == 0:
        return 1.0
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2.0**n
    return min(1.0, 2.0 * tail)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("files", nargs="+")
    ap.add_argument("--against", default="fixed,random")
    ap.add_argument("--label", action="append", default=[], help="OLD=NEW: rename a schedule")
    args = ap.parse_args()
    rename = dict(item.split("=", 1) for item in args.label)
    runs, summary = {}, {}
    for path in args.files:
        with open(path) as f:
            data = json.load(f)
        for r in data["runs"]:
            name = rename.get(r["schedule"], r["schedule"])
            runs.setdefault(name, {})[(r["mesh"], r["seed"])] = r
        for s in data["summary"]:
            summary[rename.get(s["schedule"], s["schedule"])] = s
    print("| schedule | solved | mean obtuse left | mean attempts | mean passes | mean s | attempts (solved) | passes (solved) |")
    print("|---|---|---|---|---|---|---|---|")
    for name, s in summary.items():
        print(f"| {name} | {s['solved']}/{s['runs']} | {s['mean_obtuse_left']:.2f} | {s['mean_attempts']:.0f} | "
              f"{s['mean_operator_passes']:.1f} | {s['mean_seconds']:.3f} | {s['solved_mean_attempts']:.0f} | "
              f"{s['solved_mean_operator_passes']:.1f} |")
    print()
    against = [a for a in args.against.split(",") if a]
    for base in against:
        if base not in runs:
            sys.exit(f"no schedule {base} in the files")
        for name in runs:
            if name == base:
                continue
            keys = sorted(set(runs[name]) & set(runs[base]))
            only_a = sum(runs[name][k]["solved"] and not runs[base][k]["solved"] for k in keys)
            only_b = sum(runs[base][k]["solved"] and not runs[name][k]["solved"] for k in keys)
            d = [runs[base][k]["obtuse_left"] - runs[name][k]["obtuse_left"] for k in keys]
            mean = sum(d) / len(d)
            se = math.sqrt(sum((x - mean) ** 2 for x in d) / (len(d) - 1) / len(d)) if len(d) > 1 else float("nan")
            print(f"{name} vs {base} ({len(keys)} runs): {only_a} : {only_b} (sign test p = {sign_test(only_a, only_b):.3g}); "
                  f"obtuse left, {base} minus {name}: {mean:.2f} +- {se:.2f}")


if __name__ == "__main__":
    main()
