#!/usr/bin/python3
"""Figure of a sampled plan from `steady-otg plan --csv`: position, velocity and acceleration
over time, one line per DOF. Uses matplotlib with the Agg backend (no display needed).

    plot_plan.py samples.csv figure.png [--title TITLE]

The CSV has a header `time,p_0,v_0,a_0,p_1,...`. Units are SI: each DOF's own unit u (m or
rad), so the axes read u, u/s and u/s^2.
"""
import argparse
import csv
import os

os.environ.setdefault("MPLBACKEND", "Agg")
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_samples(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    columns = {name: [float(r[i]) for r in data] for i, name in enumerate(header)}
    dofs = sum(1 for name in header if name.startswith("p_"))
    return columns, dofs


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--title", default="steady-otg plan")
    args = ap.parse_args()

    columns, dofs = read_samples(args.csv)
    t = columns["time"]
    panels = [("p", "Position", "position [u]"), ("v", "Velocity", "velocity [u/s]"),
              ("a", "Acceleration", "acceleration [u/s²]")]
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(9, 8), constrained_layout=True)
    for ax, (key, title, label) in zip(axes, panels):
        for k in range(dofs):
            ax.plot(t, columns[f"{key}_{k}"], label=f"DOF {k}", linewidth=1.4)
        ax.set_title(title)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small")
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(f"{args.title} (duration {t[-1]:.4g} s)")
    fig.savefig(args.png, dpi=110)


if __name__ == "__main__":
    main()
