#!/usr/bin/env python3
"""Heading change and lateral drift per cell of a walking sweep, from its trials.csv.

usage: walk_table.py OUT_DIR   (prints a markdown table: mean and sd over the cell's trials)
"""
import csv
import statistics
import sys


def main(argv):
    if len(argv) != 1:
        sys.exit(__doc__.strip())
    with open(argv[0] + "/trials.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    key = next(c for c in rows[0] if c.startswith("cell."))
    cells = {}
    for r in rows:
        cells.setdefault(r[key], []).append(r)
    print("| %s | trials | heading change mean [deg] | sd | min | max | drift / distance mean |"
          % key[len("cell."):])
    print("|---|---|---|---|---|---|---|")
    for name, rs in cells.items():
        h = [float(r["heading_change_deg"]) for r in rs]
        d = [abs(float(r["lateral_drift_m"])) / float(r["distance_m"]) for r in rs]
        print("| %s | %d | %+.2f | %.2f | %+.2f | %+.2f | %.1f %% |"
              % (name, len(rs), statistics.mean(h), statistics.stdev(h), min(h), max(h),
                 100 * statistics.mean(d)))


if __name__ == "__main__":
    main(sys.argv[1:])
