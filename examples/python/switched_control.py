"""Switched control: a force-controlled DOF pressing with 10 N against a stiff surface, a
frequency detector on the force, and the velocity OTG as backup. At t = 1 s the surface starts
to vibrate (a 60 Hz force disturbance): the detector fires and the DOF is switched to the
velocity OTG in the same cycle, from the last command, and brought to rest.
The plant is a toy (position follows the command; force = stiffness * penetration)."""
import argparse
import math

from steady import control
from steady.control import Channel, Source

parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("--out", default=None, help="unused (uniform example arguments)")
parser.parse_args()

force = control.ForceControl(gain=[2e-3], damping=[12.0])               # admittance
oscillation = control.FrequencyDetector(source=Source.Force, window=160,  # 20 Hz = 3.2 bins
                                        cutoff=20.0, threshold=[3.0])
supervisor = control.Supervisor()                   # has velocity_otg and position_otg
pressing = supervisor.add_submodule(force)
supervisor.add_detector(oscillation)
supervisor.configure(control.SupervisorConfig(
    dofs=1, limits=[(0.25, 5.0, 200.0)],            # v_max, a_max, j_max
    backup=control.Backup.Velocity))                # stop with the velocity OTG

signals = control.Signals(dofs=1)
supervisor.activate([control.State()], signals)
supervisor.push_primitive(control.Primitive().assign(0, pressing, 10.0))  # 10 N
stiffness, surface = 2e4, 0.001                     # [N/m], [m]
takeover = None
for cycle in range(3000):                           # 1 kHz
    signals.time = cycle * 0.001
    p = supervisor.command[0, 0]
    f = stiffness * max(0.0, p - surface)
    if signals.time >= 1.0:
        f += 8.0 * math.sin(2 * math.pi * 60.0 * signals.time)
    signals.sample(Channel.Force, 0, f)
    status = supervisor.update(signals, 0.001)      # detectors -> switching -> submodules
    if status == control.Status.TookOver and takeover is None:
        takeover = signals.time
for event in supervisor.drain_events():
    print(event["time"], event["kind"], event["detector"], event["from"], "->", event["to"])
p, v, a = supervisor.command[0]
print(f"taken over at t = {takeover} s by {supervisor.active_submodule_name(0)}; "
      f"final command p = {p:.6f}, v = {v:.1e}")
assert takeover is not None and takeover >= 1.0
assert supervisor.active_submodule_name(0) == "velocity_otg" and abs(v) < 1e-12
