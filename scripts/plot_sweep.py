#!/usr/bin/python3
"""Success rate against step height with Wilson 95 % intervals and the paper's points.

usage: plot_sweep.py SWEEP_DIR [OUT.png]   (reads SWEEP_DIR/summary.json)
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LEG_LENGTH_CM = 17.5


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: plot_sweep.py SWEEP_DIR [OUT.png]")
    sweep = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else sweep + "/success_rate.png"
    with open(sweep + "/summary.json") as f:
        summary = json.load(f)
    heights = [100 * h["height_m"] for h in summary["heights"]]
    rates = [100 * h["rate"] for h in summary["heights"]]
    lo = [100 * (h["rate"] - h["wilson95"][0]) for h in summary["heights"]]
    hi = [100 * (h["wilson95"][1] - h["rate"]) for h in summary["heights"]]
    paper = [100 * h.get("paper_rate", 1.0) for h in summary["heights"]]
    fig, ax = plt.subplots(figsize=(5, 3.4), dpi=100)
    ax.errorbar(heights, rates, yerr=[lo, hi], fmt="o-", capsize=4, label="amosclimb (Wilson 95 %)")
    ax.plot(heights, paper, "s", color="tab:red", label="paper (20 trials each)")
    ax.set_xlabel("step height [cm]")
    ax.set_ylabel("climbed [%]")
    ax.set_ylim(-5, 108)
    ax.set_title(summary.get("experiment", ""))
    top = ax.secondary_xaxis("top", functions=(lambda h: 100 * h / LEG_LENGTH_CM,
                                                 lambda p: p * LEG_LENGTH_CM / 100))
    top.set_xlabel("% of leg length")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    fig.savefig(out)
    print("plot:", out)


if __name__ == "__main__":
    main()
