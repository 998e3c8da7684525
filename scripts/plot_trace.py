#!/usr/bin/python3
"""A Fig. 5-style figure from a climbing trace: TC, CTr, FTi and FC of the left front leg,
the ultrasonic signal and the backbone output, with the phases shaded.

usage: plot_trace.py TRACE.csv [OUT]   (a trace from `amosclimb run ... --trace`; OUT's
extension picks the format: .png, .pdf, .svg)
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def spans(times, flags):
    """[(start, end)] of the runs where flags is true."""
    out, start = [], None
    for t, f in zip(times, flags):
        if f and start is None:
            start = t
        if not f and start is not None:
            out.append((start, t))
            start = None
    if start is not None:
        out.append((start, times[-1]))
    return out


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: plot_trace.py TRACE.csv [OUT.png]")
    path = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else path.rsplit(".", 1)[0] + "_fig5.png"
    with open(path) as f:
        rows = list(csv.DictReader(f))
    col = lambda name: [float(r[name]) for r in rows]  # noqa: E731
    t = col("time")
    panels = [("TC", col("L1_tc_sig")), ("CTr", col("L1_ctr_sig")), ("FTi", col("L1_fti_sig")),
              ("FC", col("fc_L1")), ("US", col("us_pre")), ("BJ", col("sigma_bj"))]
    # phases: rearing (bj up), searching (front leg searching), flexion (bj down)
    rearing = spans(t, [b > 0.1 for b in col("sigma_bj")])
    searching = spans(t, [d > 4 and fc > 0 for d, fc in zip(col("L1_delta_star"), col("fc_L1"))])
    flexion = spans(t, [b < -0.05 for b in col("sigma_bj")])
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(7, 7), dpi=100)
    for ax, (name, values) in zip(axes, panels):
        for a, b in rearing:
            ax.axvspan(a, b, color="0.85", lw=0)
        for a, b in searching:
            ax.axvspan(a, b, color="mistyrose", lw=0)
        for a, b in flexion:
            ax.axvspan(a, b, color="honeydew", lw=0)
        ax.plot(t, values, lw=1)
        ax.set_ylabel(name)
        ax.grid(alpha=0.3)
    axes[0].set_title("left front leg and backbone (grey: rearing, rose: searching, green: flexion)",
                      fontsize=9)
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(out)
    print("plot:", out)


if __name__ == "__main__":
    main()
