#!/usr/bin/python3
"""Success rate against step height: a marker per measured height with its Wilson 95 %
interval (no lines between sparse heights), one series per combination of the other varied
keys, offset sideways so none hides another, and the reference's points where it measured.
A limit search's fitted curve spans its searched range.

usage: plot_sweep.py SWEEP_DIR [OUT]   (reads SWEEP_DIR/summary.json; OUT's extension picks
the format: .png, .pdf, .svg)
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HEIGHT = "world.step_obstacle.height"
LEG_LENGTH_CM = 17.5


MARKERS = "osD^vP*Xph<>"


def short(key):
    """the legend names keys in full; only the height is shortened"""
    return "height" if key == HEIGHT else key


def curves(summary):
    """cells grouped by their values other than the height, in the summary's order"""
    groups = {}
    for cell in summary["cells"]:
        rest = tuple((short(k), v) for k, v in cell["values"].items() if k != HEIGHT)
        groups.setdefault(rest, []).append(cell)
    return groups


def label(rest):
    return ", ".join(f"{v}" if k == "variant" else f"{k} {v}" for k, v in rest) or "amosclimb"


def bar_plot(summary, ax):
    """no height varied: one bar per cell"""
    cells = summary["cells"]
    names = [label(tuple((short(k), v) for k, v in c["values"].items())) for c in cells]
    rates = [100 * c["rate"] for c in cells]
    lo = [100 * (c["rate"] - c["wilson95"][0]) for c in cells]
    hi = [100 * (c["wilson95"][1] - c["rate"]) for c in cells]
    ax.bar(range(len(cells)), rates, yerr=[lo, hi], capsize=3, color="tab:blue")
    ax.set_xticks(range(len(cells)), names, rotation=45, ha="right", fontsize=7)
    ax.set_ylabel("climbed [%]")


def fit_plot(limit, ax):
    """the logistic curve `amosclimb limit` fitted, with its h50 and h95"""
    import math
    fit = limit["fit"]
    if not fit["valid"]:
        return
    lo, hi = (100 * v for v in limit.get("search_range_m", [0.09, 0.21]))
    xs = [lo + (hi - lo) * i / 240 for i in range(241)]
    ys = [100 / (1 + math.exp(-(fit["b0"] + fit["b1_per_cm"] * (x - 100 * fit["centre_m"]))))
          for x in xs]
    ax.plot(xs, ys, "-", color="gray", lw=1, label="logistic fit")
    for e in limit["estimates"]:
        lo, hi = (100 * v for v in e["ci95_m"])
        ax.errorbar([100 * e["height_m"]], [100 * e["target"]], xerr=[[100 * e["height_m"] - lo],
                    [hi - 100 * e["height_m"]]], fmt="D", color="black", capsize=3, ms=4)


def height_plot(summary, ax, limit=None):
    groups = curves(summary)
    heights = sorted({100 * c["values"][HEIGHT] for c in summary["cells"]})
    gaps = [b - a for a, b in zip(heights, heights[1:])]
    # series side by side within a fifth of the smallest spacing, so none covers another
    spread = 0.2 * (min(gaps) if gaps else 1.0)
    n = len(groups)
    for i, (rest, cells) in enumerate(groups.items()):
        cells = sorted(cells, key=lambda c: c["values"][HEIGHT])
        h = [100 * c["values"][HEIGHT] for c in cells]
        r = [100 * c["rate"] for c in cells]
        lo = [100 * (c["rate"] - c["wilson95"][0]) for c in cells]
        hi = [100 * (c["wilson95"][1] - c["rate"]) for c in cells]
        dx = spread * (i - (n - 1) / 2) / max(1, n - 1) * 2 if n > 1 else 0.0
        # a line only where heights are dense enough to read as a curve (never over a fit)
        dense = len(h) > 8 and not limit
        ax.errorbar([x + dx for x in h], r, yerr=[lo, hi], fmt=MARKERS[i % len(MARKERS)],
                    ls="-" if dense else "none", lw=0.8, capsize=3, ms=5, mfc="none" if i % 2 else None,
                    label=label(rest))
    ref = [c for c in summary["cells"] if c.get("reference")]
    if ref:
        ax.plot([100 * c["values"][HEIGHT] for c in ref],
                [100 * c["reference"]["successes"] / c["reference"]["trials"] for c in ref],
                "s", color="tab:red", mfc="none", ms=9, label=summary.get("reference") or "paper")
    ax.set_xlabel("step height [cm]")
    ax.set_ylabel("climbed [%]")
    if limit:
        fit_plot(limit, ax)
    top = ax.secondary_xaxis("top", functions=(lambda x: 100 * x / LEG_LENGTH_CM,
                                                 lambda p: p * LEG_LENGTH_CM / 100))
    top.set_xlabel("% of leg length")
    # the legend beside the axes when it is long, so it hides no point
    if n > 4 or max(len(label(r)) for r in groups) > 30:
        ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=7, frameon=False)
    else:
        ax.legend(loc="lower left", fontsize=7, framealpha=0.85)


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: plot_sweep.py SWEEP_DIR [OUT.png]")
    sweep = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else sweep + "/success_rate.png"
    with open(sweep + "/summary.json") as f:
        summary = json.load(f)
    fig, ax = plt.subplots(figsize=(7.5, 3.8), dpi=100)
    limit = None
    if os.path.exists(sweep + "/limit.json"):
        with open(sweep + "/limit.json") as f:
            limit = json.load(f)
    if HEIGHT in summary.get("keys", []):
        height_plot(summary, ax, limit)
    else:
        bar_plot(summary, ax)
    ax.set_ylim(-5, 108)
    ax.set_title(summary.get("experiment", ""))
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, bbox_inches="tight")
    print("plot:", out)


if __name__ == "__main__":
    main()
