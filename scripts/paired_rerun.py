#!/usr/bin/env python3
"""Re-runs a sweep's recorded trials with one more setting, from the same seeds and drawn
values, and prints the outcomes side by side (a paired comparison).

usage: scripts/paired_rerun.py SWEEP_DIR ID_PREFIX --set KEY=VALUE [--set ...]
                               [--base KEY=VALUE ...] [--jobs N] [--bin PATH]

Each trial is run twice from its record (seed and overrides): once with --base only, which
must give the recorded outcome (the check that the re-run is the same trial), and once with
--base and --set. The counts and McNemar's exact p on the discordant pairs end the table.
"""
import argparse
import concurrent.futures
import glob
import json
import math
import os
import subprocess
import sys


def fail(message):
    print(f"paired_rerun.py: error: {message}", file=sys.stderr)
    sys.exit(2)


def run(binary, scenario, record, extra):
    cmd = [binary, "run", scenario, "--seed", str(record["seed"]), "--json"]
    for item in record["overrides"] + extra:
        cmd += ["--set", item]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode not in (0, 1):
        fail(f"{' '.join(cmd)} exited {out.returncode}: {out.stderr.strip()}")
    result = json.loads(out.stdout)
    return result["outcome"], result.get("time_to_climb_s")


def mcnemar_exact(b, c):
    n = b + c
    if n == 0:
        return 1.0
    tail = sum(math.comb(n, k) for k in range(min(b, c) + 1)) / 2 ** n
    return min(1.0, 2 * tail)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sweep_dir")
    ap.add_argument("prefix")
    ap.add_argument("--set", action="append", default=[], dest="changes")
    ap.add_argument("--base", action="append", default=[])
    ap.add_argument("--jobs", type=int, default=os.cpu_count())
    ap.add_argument("--bin", default="build/bin/amosclimb")
    a = ap.parse_args()
    try:
        with open(os.path.join(a.sweep_dir, "sweep.json")) as f:
            scenario = json.load(f)["scenario"]
    except (OSError, ValueError, KeyError) as e:
        fail(f"{a.sweep_dir}/sweep.json: {e}")
    paths = sorted(glob.glob(os.path.join(a.sweep_dir, "trials", a.prefix + "*.json")))
    if not paths:
        fail(f"no trial {a.prefix}* in {a.sweep_dir}/trials")
    records = [json.load(open(p)) for p in paths]
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        base = list(pool.map(lambda r: run(a.bin, scenario, r, a.base), records))
        changed = list(pool.map(lambda r: run(a.bin, scenario, r, a.base + a.changes), records))
    change = " ".join(a.changes)
    print(f"{'trial':28} {'recorded':10} {'re-run':10} {change}")
    both = only_base = only_changed = 0
    for r, (b_out, b_ttc), (c_out, c_ttc) in zip(records, base, changed):
        if b_out != r["outcome"]:
            fail(f"{r['id']} re-ran {b_out}, recorded {r['outcome']}")
        ttc = f" {c_ttc:.1f} s" if c_ttc else ""
        print(f"{r['id']:28} {r['outcome']:10} {b_out:10} {c_out}{ttc}")
        climbed_b, climbed_c = b_out == "climbed", c_out == "climbed"
        both += climbed_b and climbed_c
        only_base += climbed_b and not climbed_c
        only_changed += climbed_c and not climbed_b
    n = len(records)
    print(f"climbed: as recorded {both + only_base}/{n}, with {change} {both + only_changed}/{n}; "
          f"only as recorded {only_base}, only with the change {only_changed}, "
          f"McNemar exact p {mcnemar_exact(only_base, only_changed):.3g}")


if __name__ == "__main__":
    main()
