#!/usr/bin/env python3
"""Figures of a steady-sim run, in the manner of Figs. 5-8 of Kroeger & Wahl.

    plot_sim.py RUN_DIR [--prefix NAME]

RUN_DIR holds log.csv, events.jsonl and run.json as `steady-sim run` writes them. Writes, as
PNG and SVG into RUN_DIR:
  <prefix>-pva     position, velocity and acceleration over time for each of the six DOFs
                   (command and measurement), the detection/switch instant marked, the
                   limits dashed, the safe pose dotted (position backup);
  <prefix>-phase   each DOF's command in the velocity-acceleration plane from the switch on,
                   start and end marked;
  <prefix>-sensors the sensor signals the controller saw (force, distance, image features);
  <prefix>-jerk    (with a takeover) the commanded jerk of each DOF over the backup's motion,
                   in units of its j_max: eqn (13), the OTG switching it among {-J, 0, +J}.
The default prefix is "sim-<scenario>" (with "-off" when the supervisor was off).
Needs matplotlib (Debian's python3-matplotlib; run with /usr/bin/python3, MPLBACKEND=Agg).
"""

import argparse
import csv
import json
import math
import os
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DOFS = ["x", "y", "z", "rx", "ry", "rz"]
UNITS = {"p": ["m", "m", "m", "rad", "rad", "rad"],
         "v": ["m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"],
         "a": ["m/s²", "m/s²", "m/s²", "rad/s²", "rad/s²", "rad/s²"]}
NAMES = {"p": "position", "v": "velocity", "a": "acceleration"}
# One colour per submodule name, stable across figures.
PALETTE = ["#1f77b4", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22"]
BACKUP_COLOURS = {"velocity_otg": "#d62728", "position_otg": "#ff7f0e"}


def read_log(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    cols = {}
    for key in rows[0].keys():
        if key.startswith("sigma_"):
            cols[key] = [r[key] for r in rows]
        else:
            cols[key] = [float(r[key]) for r in rows]
    return cols


def read_events(path):
    events = []
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                line = line.strip()
                if line:
                    events.append(json.loads(line))
    return events


def segments(t, sigma):
    """Runs of equal sigma: (start_index, end_index, name)."""
    out, start = [], 0
    for i in range(1, len(sigma) + 1):
        if i == len(sigma) or sigma[i] != sigma[start]:
            out.append((start, i, sigma[start]))
            start = i
    return out


def colour_of(name, table):
    if name in BACKUP_COLOURS:
        return BACKUP_COLOURS[name]
    if name not in table:
        table[name] = PALETTE[len(table) % len(PALETTE)]
    return table[name]


def mark_events(ax, run, label=False):
    det = run.get("detection_time")
    tko = run.get("takeover_time")
    if tko is not None:
        ax.axvline(tko, color="#d62728", lw=1.0, ls="-",
                   label="switch to %s" % run.get("backup", "backup") if label else None)
    elif det is not None:
        ax.axvline(det, color="#d62728", lw=1.0, ls="--",
                   label="detection (no takeover)" if label else None)


def plot_pva(log, run, events, out, title):
    t = log["time"]
    fig, axes = plt.subplots(3, 6, figsize=(22, 10), sharex=True)
    table = {}
    handles = {}
    for j, d in enumerate(DOFS):
        sig = log["sigma_" + d]
        for i, q in enumerate("pva"):
            ax = axes[i][j]
            cmd = log["cmd_%s_%s" % (q, d)]
            for s0, s1, name in segments(t, sig):
                h, = ax.plot(t[s0:s1 + 1], cmd[s0:s1 + 1], color=colour_of(name, table), lw=1.4)
                handles.setdefault("command: " + name, h)
            if q in "pv":
                meas = log["meas_%s_%s" % (q, d)]
                h, = ax.plot(t, meas, color="black", lw=0.6, alpha=0.55)
                handles.setdefault("measured", h)
            if q == "v":
                lim = run["v_max"][j]
                h = ax.axhline(lim, color="grey", ls="--", lw=0.7)
                ax.axhline(-lim, color="grey", ls="--", lw=0.7)
                handles.setdefault("limits (v_max, a_max)", h)
            if q == "a":
                lim = run["a_max"][j]
                ax.axhline(lim, color="grey", ls="--", lw=0.7)
                ax.axhline(-lim, color="grey", ls="--", lw=0.7)
                amax = run.get("takeover_a_max")
                if run.get("takeover_time") is not None and amax and amax[j]:
                    h = ax.hlines([amax[j], -amax[j]], run["takeover_time"], t[-1],
                                  color="#d62728", ls=":", lw=0.9)
                    handles.setdefault("a_max at takeover (eqn 11)", h)
            if q == "p" and run.get("position_backup") and run.get("takeover_time") is not None:
                h = ax.axhline(run["safe_pose"][j], color="#ff7f0e", ls=":", lw=0.9)
                handles.setdefault("safe pose", h)
            mark_events(ax, run)
            ax.grid(True, lw=0.3)
            if i == 0:
                ax.set_title("DOF %s" % d)
            if j == 0 or True:
                ax.set_ylabel("%s [%s]" % (NAMES[q], UNITS[q][j]), fontsize=8)
            if i == 2:
                ax.set_xlabel("time [s]")
            ax.tick_params(labelsize=7)
    sw = run.get("takeover_time")
    if sw is not None:
        handles["switch to %s (t = %.3f s)" % (run.get("backup"), sw)] = axes[0][0].axvline(
            sw, color="#d62728", lw=1.0)
    elif run.get("detection_time") is not None:
        handles["detection, no takeover (t = %.3f s)" % run["detection_time"]] = \
            axes[0][0].axvline(run["detection_time"], color="#d62728", lw=1.0, ls="--")
    fig.legend(list(handles.values()), list(handles.keys()), loc="lower center",
               ncol=min(6, len(handles)), fontsize=9, frameon=False)
    fig.suptitle(title, fontsize=13)
    fig.tight_layout(rect=(0, 0.05, 1, 0.96))
    save(fig, out)


def plot_phase(log, run, out, title):
    t = log["time"]
    start_t = run.get("takeover_time")
    if start_t is None:
        start_t = run.get("detection_time")
    if start_t is None:
        start_t = t[0]
    # From the last command before the switch, so that the continuity at the switch shows.
    i0 = max(0, next((i for i, x in enumerate(t) if x >= start_t), 0) - 1)
    fig, axes = plt.subplots(2, 3, figsize=(14, 8.5))
    for j, d in enumerate(DOFS):
        ax = axes[j // 3][j % 3]
        v = log["cmd_v_" + d][i0:]
        a = log["cmd_a_" + d][i0:]
        ax.plot(v, a, color="#d62728" if run.get("takeover_time") is not None else "#1f77b4",
                lw=1.2, label="command from t = %.3f s" % t[i0])
        ax.plot(v[:1], a[:1], "o", color="black", ms=5, label="last command before the switch")
        ax.plot(v[-1:], a[-1:], "s", color="#2ca02c", ms=5, label="end")
        al = run["a_max"][j]
        amax = run.get("takeover_a_max")
        if run.get("takeover_time") is not None and amax and amax[j]:
            al = amax[j]
        ax.axhline(al, color="grey", ls="--", lw=0.7)
        ax.axhline(-al, color="grey", ls="--", lw=0.7, label="±a_max of the backup")
        ax.axhline(0, color="black", lw=0.4)
        ax.axvline(0, color="black", lw=0.4)
        ax.set_title("DOF %s" % d)
        ax.set_xlabel("velocity [%s]" % UNITS["v"][j])
        ax.set_ylabel("acceleration [%s]" % UNITS["a"][j])
        ax.grid(True, lw=0.3)
        ax.tick_params(labelsize=8)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=9, frameon=False)
    fig.suptitle(title, fontsize=13)
    fig.tight_layout(rect=(0, 0.05, 1, 0.95))
    save(fig, out)


def plot_jerk(log, run, out, title):
    """Eqn (13): the backup's jerk, (a_i - a_{i-1}) / dt per DOF, over j_max."""
    t = log["time"]
    t0 = run["takeover_time"]
    done = run.get("rest_time")
    arr = [a for a in run.get("arrival_time", []) if a is not None]
    if run.get("position_backup") and arr:
        done = max(arr)
    t1 = min(t[-1], (done if done is not None else t0 + 0.5) + 0.05)
    i0 = max(1, next((i for i, x in enumerate(t) if x >= t0), 1) - 5)
    i1 = next((i for i, x in enumerate(t) if x >= t1), len(t) - 1)
    dt = run["cycle_time"]
    fig, axes = plt.subplots(6, 1, figsize=(12, 9), sharex=True)
    for j, d in enumerate(DOFS):
        ax = axes[j]
        a = log["cmd_a_" + d]
        jerk = [(a[i] - a[i - 1]) / dt / run["j_max"][j] for i in range(i0, i1 + 1)]
        ax.step(t[i0:i1 + 1], jerk, where="post", color="#d62728", lw=1.0)
        ax.axvline(t0, color="black", ls=":", lw=0.8)
        ax.set_yticks([-1, 0, 1])
        ax.set_yticklabels(["-J", "0", "+J"])
        ax.set_ylim(-1.3, 1.3)
        ax.set_ylabel(d, rotation=0, labelpad=12)
        ax.grid(True, lw=0.3)
    axes[-1].set_xlabel("time [s] (dotted: the switch to %s)" % run.get("backup"))
    fig.suptitle(title, fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    save(fig, out)


def plot_sensors(log, run, out, title):
    t = log["time"]
    fig, axes = plt.subplots(2, 2, figsize=(14, 8), sharex=True)
    panels = [
        (axes[0][0], ["ft_fx", "ft_fy", "ft_fz"], "force on the environment [N]"),
        (axes[0][1], ["ft_tx", "ft_ty", "ft_tz"], "torque about the TCP [N m]"),
        (axes[1][0], ["range"], "rangefinder distance [m]"),
        (axes[1][1], ["img_u", "img_v", "img_size"], "image features [px]"),
    ]
    for ax, cols, label in panels:
        for c in cols:
            if c in log:
                ax.plot(t, log[c], lw=0.8, label=c)
        mark_events(ax, run, label=True)
        ax.set_ylabel(label)
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=8, loc="best")
    for ax in axes[1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(title, fontsize=13)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    save(fig, out)


def save(fig, stem):
    fig.savefig(stem + ".png", dpi=110)
    fig.savefig(stem + ".svg")
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--prefix", default=None)
    args = parser.parse_args()
    d = args.run_dir
    log = read_log(os.path.join(d, "log.csv"))
    events = read_events(os.path.join(d, "events.jsonl"))
    with open(os.path.join(d, "run.json")) as f:
        run = json.load(f)
    prefix = args.prefix or "sim-%s%s" % (run["scenario"], "" if run["supervisor"] else "-off")
    stem = os.path.join(d, prefix)
    sup = "supervisor on" if run["supervisor"] else "supervisor OFF (detectors only report)"
    what = ""
    if run.get("takeover_time") is not None:
        what = "; '%s' fired at t = %.3f s, all DOFs to %s" % (
            run.get("detector"), run["takeover_time"], run.get("backup"))
        if run.get("rest_time") is not None:
            what += ", at rest at t = %.3f s" % run["rest_time"]
        arr = [a for a in run.get("arrival_time", []) if a is not None]
        if run.get("position_backup") and len(arr) == 6:
            what += ", safe pose reached at t = %.3f s" % max(arr)
    elif run.get("detection_time") is not None:
        what = "; '%s' fired at t = %.3f s but nothing takes over" % (
            run.get("detector"), run["detection_time"])
    head = "%s (%s)%s" % (run["scenario"], sup, what)
    narrow = "\n".join(textwrap.wrap(head, 110))
    plot_pva(log, run, events, stem + "-pva",
             head + "\nposition, velocity and acceleration of the six Cartesian DOFs "
             "(colour: active submodule)")
    plot_phase(log, run, stem + "-phase",
               narrow + "\nvelocity-acceleration plane of the command from the switch on")
    plot_sensors(log, run, stem + "-sensors", narrow + "\nsensor signals as the controller saw them")
    if run.get("takeover_time") is not None:
        plot_jerk(log, run, stem + "-jerk",
                  narrow + "\neqn (13): the commanded jerk over j_max from the switch on "
                  "(values in {-J, 0, +J}; between them, a cycle holding a switch instant)")
        print("plot_sim: wrote %s-{pva,phase,sensors,jerk}.{png,svg}" % stem)
    else:
        print("plot_sim: wrote %s-{pva,phase,sensors}.{png,svg}" % stem)
    return 0


if __name__ == "__main__":
    sys.exit(main())
