# The paper's second experiment (Kröger & Wahl, Figs. 7 and 8): an acceleration-amplitude
# detector triggers, and the position-based OTG takes all six DOFs to a safe pose, arriving
# together (time synchronization), continuous in p, v and a.
#
# The story on the simulated RX60: a hand camera (50 Hz, 3 ms latency) sees a target on the
# table; image-based visual servoing centres it in x, y while distance control holds z from
# the rangefinder, and the orientation is held. At t = 0.5 s the task switches x, y to a
# visual servo with a gain too high for the camera's delay, asked to shift the target by 2 px
# in the image: the loop oscillates with growing amplitude. When a commanded acceleration
# exceeds 4 m/s², the position OTG takes every DOF to the safe pose (0.1 m above the start,
# turned a little), all arriving together, with a_max from eqn (11).
#
# Run:  steady-sim run scenarios/paper-pose-stop.yaml --out out/paper-pose-stop
#       (add --supervisor off to watch the oscillation grow to the velocity limits)
name: paper-pose-stop
description: >
  Visual servoing with too high a gain for the camera delay oscillates with growing
  amplitude; an acceleration-amplitude detector fires and the position OTG takes all six DOFs
  to a safe pose, arriving together.
duration: 3.2
seed: 1
cycle_time: 0.001

robot:
  model: ../models/rx60.xml
  start_joints_deg: [0, 30, 90, 0, 60, 0]
  joint_bandwidth_hz: 20

# The tool turns at most 0.15 rad/s (8.6 °/s): the camera has to keep the target in view,
# and the orientation is held during the servoing anyway. The retreat's 0.3 rad turn about z
# then sets its duration, about 2 s, as long as the paper's (662 -> 2816 ms).
limits:
  max_velocity:     [0.5, 0.5, 0.5, 0.15, 0.15, 0.15]
  max_acceleration: [15, 15, 15, 10, 10, 10]
  max_jerk:         [200, 200, 200, 400, 400, 400]

sensors:
  ft: {noise_force: 0.2, noise_torque: 0.01}
  range: {rate: 1000, noise: 0.0003, min: 0.02, max: 0.5}
  camera: {rate: 50, latency: 3, noise: 0.2, focal: 600}
  joint_torque: {noise: 0.05}

submodules:
  - {name: hold, type: trajectory}
  - {name: visual_servo, type: visual_servo, gain: 5}         # λ [1/s]
  - name: visual_servo_fast      # too fast for a 50 Hz camera, and asked to move the target
    type: visual_servo           # 2 px to the right in the image
    gain: 75
    desired_u: 322
  - name: distance_control       # v = gain · direction · (d - d_set)
    type: distance
    gain: {z: 5}
    direction: {z: -1}           # moving up (+z) takes the table farther away

tasks:
  - name: center_target
    dofs:
      x: {submodule: visual_servo}
      y: {submodule: visual_servo}
      z: {submodule: distance_control, distance: 0.115}
      others: {submodule: hold}
    stop: {time: 0.5}
  - name: track_fast
    dofs:
      x: {submodule: visual_servo_fast}
      y: {submodule: visual_servo_fast}
    stop: {time: 10}

detectors:
  - name: acceleration_amplitude
    type: amplitude
    source: commanded_acceleration
    max: [4, 4, 4, 8, 8, 8]
  - name: range_malfunction      # should stay quiet here
    type: malfunction
    channel: distance
    dofs: [z]
    stale_after: 0.01
    max_jump: {z: 0.02}

backup:
  strategy: position
  scope: all
  latch: true
  # The safe pose, relative to the start pose (DOFs not named: the start value).
  safe_pose_offset: {z: 0.10, rx: -0.1, ry: 0.1, rz: 0.3}
  acceleration_from_dynamics: true
  torque_margin: 0.7

outputs:
  figures: true
