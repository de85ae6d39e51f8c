# The backups stop inside the workspace (issue 18 part 4). The probe sweeps through free space:
# x at 0.25 m/s towards the edge of the workspace, rz turning at 1 rad/s. The force/torque
# sensor freezes; the malfunction detector fires and the velocity OTG stops all six DOFs,
# time-synchronized (the paper's coinstantaneous stop): every DOF reaches zero velocity in the
# same cycle as the slowest, rz (a_max 2 rad/s², reduced further at the takeover by eqn (11)).
# Stretched to that duration (1.15 s), the stop of x would carry it 14.5 cm on, to x 0.674 m,
# 10 cm across the edge limits.max_position x = 0.57 m, although x alone stops within 1 cm.
# With the workspace given to the backups (limits.min_position / max_position), x stops in
# its own time, at 0.538 m, 3 cm inside, and rests there while the others finish; the other
# DOFs' stops are the same as without it, bit for bit. With `strategy: position` (back to the
# start pose, `safe_pose_offset: {x: 0}`) the stretched turn of x passes its own stop point by
# 1.1 cm (x 0.550 m); with max_position x 0.545 the position OTG turns at the stop point instead
# (tests/sim/test_simulation.cpp, Workspace.*, runs both backups with and without the bound).
#
# Run:  steady-sim run scenarios/workspace-stop.yaml --out out/workspace-stop
#       (delete the max_position line to see the synchronized stop cross the edge;
#        tests/sim/test_simulation.cpp runs both)
name: workspace-stop
description: >
  A sweep in free space towards the edge of the workspace; a frozen force sensor triggers a
  time-synchronized velocity stop, which stays inside the workspace the backups are given.
duration: 2.2          # simulated time [s]
seed: 1
cycle_time: 0.001      # the Cartesian switched controller runs at 1 kHz

robot:
  model: ../models/rx60.xml                 # relative to this file
  start_joints_deg: [0, 30, 90, 0, 60, 0]   # probe at x 0.413 m, 32 mm above the table
  joint_bandwidth_hz: 20                    # 10 kHz computed-torque joint loops

# Limits of the six Cartesian DOFs (x, y, z [m]; rx, ry, rz [rad]). The workspace bounds
# the commanded positions (world frame; a mapping may name some DOFs only): here only x.
limits:
  max_velocity:     [0.5, 0.5, 0.5, 1.0, 1.0, 1.0]
  max_acceleration: [15, 15, 15, 10, 10, 2]
  max_jerk:         [200, 200, 200, 400, 400, 400]
  max_position:     {x: 0.57}

sensors:
  ft: {rate: 1000, latency: 0, noise_force: 0.2, noise_torque: 0.01,
       force_range: 400, torque_range: 40}
  range: {rate: 1000, noise: 0.0003, min: 0.02, max: 0.5}
  camera: {rate: 100, latency: 2, noise: 0.2}
  joint_torque: {noise: 0.05}

submodules:
  - {name: sweep, type: velocity}            # constant-velocity motion (a velocity OTG)
  - {name: hold, type: trajectory}           # trajectory following (position OTG)

tasks:
  - name: sweep                  # x towards the edge, turning about z; the rest held
    dofs:
      x: {submodule: sweep, velocity: 0.25}
      rz: {submodule: sweep, velocity: 1.0}
      others: {submodule: hold}
    stop: {time: 10}

detectors:
  - name: ft_malfunction         # a live sensor is never stuck for 50 ms (noise)
    type: malfunction
    channel: force
    dofs: [z]
    stale_after: 0.01
    stuck_after: 0.05

backup:
  strategy: velocity             # the velocity-based OTG, to zero velocity
  scope: all                     # all six DOFs switch
  latch: true
  stop_velocity: 0
  synchronization: time          # all DOFs reach zero velocity together
  acceleration_from_dynamics: true   # eqn (11) at the takeover instant
  torque_margin: 0.7

# The sensor freezes at t = 0.45 s: the detector fires 50 ms later, x about 4 cm from the edge.
faults:
  - {sensor: ft, kind: freeze, start: 0.45}

outputs:
  figures: true
