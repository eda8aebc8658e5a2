#!/usr/bin/env python3
"""Runs `ninety remesh` over the MeshImp data set several times per mesh and
prints the README's results table (medians) plus a JSON record of every run.

usage: bench/dataset_table.py [--runs 3] [--threads 1] [--data ../shared/data/meshimp] [--json out.json]
"""
import argparse, glob, json, os, statistics, subprocess, sys, tempfile

ap = argparse.ArgumentParser()
ap.add_argument("--runs", type=int, default=3)
ap.add_argument("--threads", type=int, default=1)
ap.add_argument("--data", default=os.path.join(os.path.dirname(__file__), "..", "..", "shared", "data", "meshimp"))
ap.add_argument("--binary", default=os.path.join(os.path.dirname(__file__), "..", "build", "ninety"))
ap.add_argument("--json", default=None)
args = ap.parse_args()

meshes = sorted(glob.glob(os.path.join(args.data, "*.obj")))
if not meshes:
    sys.exit(f"no meshes in {args.data}")
records = []
print("| mesh | obtuse in | obtuse out | V in | V out | min angle in | min angle out | max angle out | passes | seconds (median of %d) | contract |" % args.runs)
print("|---|---|---|---|---|---|---|---|---|---|---|")
with tempfile.TemporaryDirectory() as tmp:
    for path in meshes:
        name = os.path.splitext(os.path.basename(path))[0]
        runs = []
        for _ in range(args.runs):
            out, rep = os.path.join(tmp, name + ".obj"), os.path.join(tmp, name + ".json")
            subprocess.run([args.binary, "remesh", path, "-o", out, "--report", rep, "--quiet",
                            "--threads", str(args.threads)], check=True, stdout=subprocess.DEVNULL)
            runs.append(json.load(open(rep)))
        check = subprocess.run([args.binary, "check", path, out, "--json"], capture_output=True, text=True)
        ok = json.loads(check.stdout)["ok"]
        r = runs[0]
        secs = statistics.median(x["seconds"] for x in runs)
        records.append({"mesh": name, "runs": runs, "median_seconds": secs, "contract_ok": ok})
        print(f"| {name} | {r['obtuse_in']} | {r['obtuse_out']} | {r['vertices_in']} | {r['vertices_out']} | "
              f"{r['min_angle_in']:.2f} | {r['min_angle_out']:.2f} | {r['max_angle_out']:.4f} | {r['passes']} | "
              f"{secs:.2f} | {'holds' if ok else 'BROKEN'} |", flush=True)
total = sum(r["median_seconds"] for r in records if r["mesh"] != "gargoyle")
print(f"\nsum of medians without gargoyle: {total:.2f} s")
if args.json:
    json.dump({"threads": args.threads, "records": records, "sum_without_gargoyle": total}, open(args.json, "w"), indent=1)
