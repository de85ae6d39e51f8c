"""Runs the paper's first experiment on the simulated arm (the whole scenario) and plots the
commanded velocities with the takeover into OUT/sim_run.png (matplotlib, Agg). Exit code 77
(skipped) without matplotlib or the MuJoCo layer."""
import argparse
import os
import sys

import steady

parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("--out", default="out/python")
args = parser.parse_args()
if not steady.HAS_SIM:
    print("steady was built without the MuJoCo layer")
    sys.exit(77)
from steady import sim  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
scenario = os.path.join(here, "..", "..", "scenarios", "paper-velocity-stop.yaml")
run = sim.run(scenario)
print(run.summary_text)
t = run.log["time"]
print(f"{len(t)} cycles, {len(run.columns)} columns, {len(run.events)} events; "
      f"takeover at {run.summary['takeover_time']} s")
assert run.summary["takeover_time"] is not None

try:
    import matplotlib
except ImportError:
    print("matplotlib (Debian python3-matplotlib) is not installed: no figure")
    sys.exit(77)
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

fig, ax = plt.subplots(figsize=(9, 4))
for d in ("x", "y", "z", "rx", "ry", "rz"):
    ax.plot(t, run.log["cmd_v_" + d], label=d)
ax.axvline(run.summary["takeover_time"], color="k", ls="--", label="takeover")
ax.set_xlabel("time [s]")
ax.set_ylabel("commanded velocity")
ax.legend(ncol=7, fontsize="small")
os.makedirs(args.out, exist_ok=True)
path = os.path.join(args.out, "sim_run.png")
fig.savefig(path, dpi=100)
print("wrote", path)
