"""Plans the 6-DOF stop of examples/stop_6dof.json offline and plots p, v, a over time
(matplotlib, Agg backend) into OUT/plan_6dof.png. Exit code 77 (skipped) without matplotlib."""
import argparse
import json
import os
import sys

import numpy as np

from steady import otg

parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("--out", default="out/python")
args = parser.parse_args()

here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "..", "stop_6dof.json")) as f:
    problem = json.load(f)
problem.pop("id")
inp = otg.InputParameters(**problem, max_velocity=[np.inf] * 6)  # unused by the velocity interface
traj = otg.calculate(inp, cycle_time=0.001)
t = np.linspace(0.0, traj.duration, 2001)
p, v, a = traj.at_time(t)  # one call: arrays of shape (2001, 6)
print(f"6-DOF stop: {traj.duration:.6f} s; final velocity {np.abs(v[-1]).max():.1e}")
for k, e in enumerate(traj.position_extrema()):
    print(f"  DOF {k}: minimum duration {traj.minimum_duration(k):.6f} s, "
          f"p in [{e.p_min:.4f}, {e.p_max:.4f}]")

try:
    import matplotlib
except ImportError:
    print("matplotlib (Debian python3-matplotlib) is not installed: no figure")
    sys.exit(77)
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 8))
for ax, data, label in zip(axes, (p, v, a), ("position", "velocity", "acceleration")):
    ax.plot(t, data)
    ax.set_ylabel(label)
    ax.grid(True, alpha=0.3)
axes[0].legend([f"DOF {k}" for k in range(6)], ncol=6, fontsize="small")
axes[-1].set_xlabel("time [s]")
fig.suptitle("time-synchronized 6-DOF stop")
os.makedirs(args.out, exist_ok=True)
path = os.path.join(args.out, "plan_6dof.png")
fig.savefig(path, dpi=100)
print("wrote", path)
