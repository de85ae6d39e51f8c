# paper-velocity-stop.yaml with the time-synchronized velocity stop instead of the paper's
# per-DOF one: backup.synchronization, and the rotational acceleration limit (see limits).
# The paper's first experiment (Kröger & Wahl, Figs. 5 and 6): a sensor-guided motion becomes
# unstable; the velocity signals trigger a detector; all six DOFs switch to the velocity-based
# OTG in the same cycle and come to rest (zero velocity), continuous in p, v and a.
#
# The story on the simulated RX60: the probe approaches the table, presses on it with a
# well-tuned admittance (force control) in z and zero-torque control in rx, ry, while x, y
# and rz slide at constant speed for 2.78 s (the paper's sensor-guided phase lasts 3.29 s). Then
# the task switches z, rx, ry to a second force
# controller whose gain is ten times higher (a tuning for a soft surface), and it asks for
# twice the force. On the stiff table that loop is unstable: the probe starts to bounce
# (contact, lift-off, impact). The commanded z velocity changes sign ever faster; the
# switching-rate detector on the commanded velocities fires, and the velocity OTG stops all
# six DOFs with a_max from the forward dynamics and the torque limits (eqn (11)), each DOF
# by its own single-DOF algorithm (Sec. III-A, Fig. 2), unsynchronized, in its own minimum
# time, as in the paper's Fig. 5. paper-velocity-stop-sync.yaml is the same run with the
# time-synchronized stop (all DOFs reach zero velocity together).
#
# Run:  steady-sim run scenarios/paper-velocity-stop-sync.yaml --out out/paper-velocity-stop-sync
#       (add --supervisor off to watch the bouncing go on)
name: paper-velocity-stop-sync
description: >
  Force control against a stiff table becomes unstable (bouncing); a velocity sign-change
  detector fires and the velocity OTG brings all six DOFs to rest.
duration: 4.0          # simulated time [s]
seed: 1
cycle_time: 0.001      # the Cartesian switched controller runs at 1 kHz

robot:
  model: ../models/rx60.xml                 # relative to this file
  start_joints_deg: [0, 30, 90, 0, 60, 0]   # probe 32 mm above the table, pointing down
  joint_bandwidth_hz: 20                    # 10 kHz computed-torque joint loops

# Limits of the six Cartesian DOFs (x, y, z [m]; rx, ry, rz [rad]), for the closed-loop
# controllers and the backups alike. The a_max of the backup is reduced at the takeover to
# what the torque limits allow (eqn (11)). Unlike paper-velocity-stop.yaml, the tool's
# angular acceleration may reach 10 rad/s², so that the stop stays short (about 0.1 s): a
# synchronized stop stretches z's to the slowest DOF's, and z is moving into the table when
# the bounce is detected. With paper-velocity-stop's 2.5 rad/s² the stop takes 0.33 s and z,
# stretched to it, presses the probe 3 mm further in (400 N, joint 5 at 105 % of its torque).
limits:
  max_velocity:     [0.5, 0.5, 0.5, 1.0, 1.0, 1.0]
  max_acceleration: [15, 15, 15, 10, 10, 10]
  max_jerk:         [200, 200, 200, 400, 400, 400]

sensors:
  ft: {rate: 1000, latency: 0, noise_force: 0.2, noise_torque: 0.01,
       force_range: 400, torque_range: 40}
  range: {rate: 1000, noise: 0.0003, min: 0.02, max: 0.5}
  camera: {rate: 100, latency: 2, noise: 0.2}
  joint_torque: {noise: 0.05}

submodules:
  - {name: guarded_move, type: velocity}     # constant-velocity motion (a velocity OTG)
  - {name: hold, type: trajectory}           # trajectory following (position OTG)
  - name: force_control                      # admittance: a = gain (F_set - F) - damping v
    type: force
    gain: {z: 0.03, rx: 0.5, ry: 0.5}        # [(m/s²)/N], [(rad/s²)/(N m)]
    damping: {z: 40, rx: 20, ry: 20}         # [1/s]
  - name: force_control_fast                 # the same with 8x the gain in z: unstable here
    type: force
    gain: {z: 0.25, rx: 0.5, ry: 0.5}
    damping: {z: 40, rx: 20, ry: 20}

tasks:
  - name: approach               # down at 0.1 m/s until the probe pushes with 3 N
    dofs:
      z: {submodule: guarded_move, velocity: -0.1}
      others: {submodule: hold}  # hold the start pose
    stop: {signal: force, dof: z, below: -3.0, time: 4.0}
  - name: press_and_slide        # press with 10 N, slide along x, y and turn about z
    dofs:
      z: {submodule: force_control, force: -10}
      rx: {submodule: force_control, force: 0}
      ry: {submodule: force_control, force: 0}
      x: {submodule: guarded_move, velocity: 0.05}
      y: {submodule: guarded_move, velocity: -0.03}
      rz: {submodule: guarded_move, velocity: 0.3}
    stop: {time: 2.78}
  - name: press_harder           # 20 N with the fast controller: the loop goes unstable
    dofs:
      z: {submodule: force_control_fast, force: -20}
      rx: {submodule: force_control_fast, force: 0}
      ry: {submodule: force_control_fast, force: 0}
    stop: {time: 10}

detectors:
  # The velocity signals: more than 10 sign changes per second (beyond a dead band) of the
  # commanded velocity of a force-controlled DOF, counted over a sliding 0.25 s window.
  - name: velocity_sign_changes
    type: switching_rate
    source: commanded_velocity
    dofs: [z, rx, ry]
    window: 0.25
    max_rate: 10
    dead_band: [0.01, 0.01, 0.01, 0.02, 0.02, 0.02]
  # Watchdogs that should stay quiet here.
  - name: ft_malfunction
    type: malfunction
    channel: force
    dofs: [z]
    stale_after: 0.01
    stuck_after: 0.05

backup:
  strategy: velocity             # the velocity-based OTG, to zero velocity
  scope: all                     # all six DOFs switch, as in the paper
  latch: true
  stop_velocity: 0
  synchronization: time          # all six DOFs reach zero velocity in the same cycle: the
                                 # faster stops are stretched to the slowest one (z here)
  acceleration_from_dynamics: true   # eqn (11) at the takeover instant
  torque_margin: 0.7                 # leave 30 % of each torque to the joint feedback

outputs:
  figures: true
