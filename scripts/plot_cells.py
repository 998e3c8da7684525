#!/usr/bin/python3
"""One-factor-at-a-time study: the rate of every cell as a bar with its Wilson 95 % interval,
a panel per height, the nominal cell in green; each bar labelled with its full key and value.

usage: plot_cells.py SWEEP_DIR [OUT]   (OUT's extension picks the format: .png, .pdf, .svg)
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HEIGHT = "world.step_obstacle.height"


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: plot_cells.py SWEEP_DIR [OUT]")
    sweep = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else sweep + "/cells.png"
    with open(sweep + "/summary.json") as f:
        summary = json.load(f)
    heights = sorted({c["values"].get(HEIGHT) for c in summary["cells"]}, key=lambda h: h or 0)
    fig, axes = plt.subplots(len(heights), 1, figsize=(8, 2.6 * len(heights)), dpi=100,
                             squeeze=False)
    for ax, h in zip(axes[:, 0], heights):
        cells = [c for c in summary["cells"] if c["values"].get(HEIGHT) == h]
        names = [", ".join(f"{v}" if k == "variant" else f"{k} {v}"
                           for k, v in c["values"].items() if k != HEIGHT) for c in cells]
        rates = [100 * c["rate"] for c in cells]
        lo = [100 * (c["rate"] - c["wilson95"][0]) for c in cells]
        hi = [100 * (c["wilson95"][1] - c["rate"]) for c in cells]
        colors = ["tab:green" if n.startswith("nominal") else "tab:blue" for n in names]
        ax.bar(range(len(cells)), rates, yerr=[lo, hi], capsize=2, color=colors)
        ax.axhline(95, color="gray", lw=0.8, ls="--")
        ax.set_xticks(range(len(cells)), names, rotation=40, ha="right", fontsize=7)
        ax.set_ylim(0, 105)
        ax.set_ylabel("success: climbed or reached [%]")
        ax.set_title(f"{summary.get('experiment', '')}: {100 * h:.0f} cm" if h else "")
    fig.tight_layout()
    fig.savefig(out, bbox_inches="tight")
    print("plot:", out)


if __name__ == "__main__":
    main()
