<!--
  A six-joint arm modelled on the Staeubli RX60, with a sensor tool and a work cell.

  Published geometry (used as given):
    base to J2 (shoulder height)   341 mm
    J2 to J3 (upper arm)           290 mm
    J3 to wrist centre (forearm)   310 mm
    wrist centre to flange          65 mm
    lateral offset (J2 to J3)       49 mm  (along the J2 axis)
    joint ranges  J1 +-160, J2 +-127.5, J3 +-134.5, J4 +-270, J5 +120.5/-109.5, J6 +-270 deg
    nominal speeds 287, 287, 319, 410, 320, 700 deg/s (enforced by the controller, not here)
    payload 2.5 kg (the tool below weighs exactly that)

  ESTIMATES, not published by the maker: every mass, centre of mass and inertia below, the
  actuator torque limits (ctrlrange), the reflected rotor inertias (armature) and the joint
  damping. Link masses sum to 44.0 kg (base 12.0 + 11.0 + 9.0 + 7.0 + 3.0 + 1.5 + 0.5),
  the published total weight of the arm. Inertias are those of solid cylinders of the
  links' rough size. The controller-side model (src/sim/arm_kinematics.cpp) uses its own,
  slightly different numbers on purpose, so that model mismatch is real.

  Zero pose: the arm stands straight up. Joint axes at zero: J1 z, J2 y, J3 y, J4 z, J5 y,
  J6 z (world axes). Frames: world W has z up; the table top is at z = 0.20 m.

  Collision groups: the tool tip (contype 1) and the arm links (contype 2) collide with the
  environment (conaffinity 3); links never collide with each other.
-->
<mujoco model="rx60">
  <compiler angle="degree" autolimits="true" inertiafromgeom="false"/>
  <!-- collision="dynamic": contacts come from contype/conaffinity only; the predefined pair
       below is not used by a plain mj_step. steady::sim's contact screen (contact_screen.hpp)
       collides it alone, with the dynamic contact's parameters, while it is the only pair
       within reach (the probe on the table), which skips MuJoCo's broad phase. -->
  <!-- Room for 200 constraint rows and 50 contacts (MuJoCo's defaults: 500 and 100). The
       paper runs use at most 4 rows (the tip's pyramidal contact) and 1 contact; the
       default's 3.2 MB mjData, zeroed and paged in three times while the model loads and the
       run starts, was a third of a run's start-up CPU (18.9 -> 13.2 ms). -->
  <size njmax="200" nconmax="50"/>
  <option timestep="0.0001" integrator="Euler" gravity="0 0 -9.81" collision="dynamic">
    <flag warmstart="enable"/>
  </option>

  <default>
    <joint type="hinge" limited="true" damping="0.5"/>
    <geom contype="2" conaffinity="0" condim="3" rgba="0.85 0.55 0.1 1"/>
    <motor ctrllimited="true" gear="1"/>
    <default class="env">
      <geom contype="1" conaffinity="3" rgba="0.6 0.6 0.6 1" friction="0.4 0.005 0.0001"/>
    </default>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="1"/>
    </default>
  </default>

  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" class="env" type="plane" size="2 2 0.05" rgba="0.3 0.3 0.35 1"/>

    <!-- The work cell: a table to push on and to measure the distance to, a wall, and a
         visual target (a 40 mm square of four marker points) lying on the table. -->
    <geom name="table" class="env" type="box" pos="0.50 0 0.10" size="0.25 0.40 0.10"
          solref="0.002 1" solimp="0.95 0.99 0.001"/>
    <geom name="wall" class="env" type="box" pos="0.95 0 0.50" size="0.02 0.60 0.50"/>
    <!-- The target lies in the world body itself, centred at (0.36, 0.055, 0.2001): a body of
         its own (a frame, no joint) cost MuJoCo some 2.5 % of every 10 kHz step. The marker
         positions are the doubles 0.36 +- 0.02, 0.055 +- 0.02 as that body's frame computed
         them, so that the camera sees the same bits. -->
    <geom name="target_plate" class="visual" type="box" pos="0.36 0.055 0.2001"
          size="0.03 0.03 0.0001" rgba="0.9 0.1 0.1 1"/>
    <site name="target_m1" pos="0.38 0.075 0.2001" size="0.004"/>
    <site name="target_m2" pos="0.33999999999999997 0.075 0.2001" size="0.004"/>
    <site name="target_m3" pos="0.33999999999999997 0.035 0.2001" size="0.004"/>
    <site name="target_m4" pos="0.38 0.035 0.2001" size="0.004"/>

    <!-- Base: fixed to the floor; 12.0 kg (estimate, it does not move). -->
    <body name="base" pos="0 0 0">
      <inertial pos="0 0 0.08" mass="12.0" diaginertia="0.08 0.08 0.06"/>
      <geom name="base_geom" type="cylinder" pos="0 0 0.09" size="0.10 0.09"/>

      <body name="link1" pos="0 0 0">
        <joint name="j1" axis="0 0 1" range="-160 160" armature="0.30" damping="2.0"/>
        <inertial pos="0 0 0.26" mass="11.0" diaginertia="0.10 0.10 0.05"/>
        <geom name="link1_geom" type="cylinder" pos="0 0 0.26" size="0.09 0.08"/>

        <body name="link2" pos="0 0 0.341">
          <joint name="j2" axis="0 1 0" range="-127.5 127.5" armature="0.30" damping="2.0"/>
          <inertial pos="0 0 0.145" mass="9.0" diaginertia="0.085 0.085 0.012"/>
          <geom name="link2_geom" type="capsule" fromto="0 0 0 0 0 0.29" size="0.055"/>

          <body name="link3" pos="0 0.049 0.29">
            <joint name="j3" axis="0 1 0" range="-134.5 134.5" armature="0.15" damping="1.0"/>
            <inertial pos="0 0 0.06" mass="7.0" diaginertia="0.030 0.030 0.008"/>
            <geom name="link3_geom" type="capsule" fromto="0 0 0 0 0 0.17" size="0.05"/>

            <body name="link4" pos="0 0 0.17">
              <joint name="j4" axis="0 0 1" range="-270 270" armature="0.04" damping="0.3"/>
              <inertial pos="0 0 0.07" mass="3.0" diaginertia="0.008 0.008 0.002"/>
              <geom name="link4_geom" type="capsule" fromto="0 0 0 0 0 0.13" size="0.04"/>

              <!-- link5 origin is the wrist centre: 0.17 + 0.14 = 0.31 from J3 -->
              <body name="link5" pos="0 0 0.14">
                <joint name="j5" axis="0 1 0" range="-109.5 120.5" armature="0.04"
                       damping="0.3"/>
                <inertial pos="0 0 0.02" mass="1.5" diaginertia="0.0015 0.0015 0.0010"/>
                <geom name="link5_geom" type="sphere" size="0.04"/>

                <body name="link6" pos="0 0 0.045">
                  <joint name="j6" axis="0 0 1" range="-270 270" armature="0.01"
                         damping="0.1"/>
                  <inertial pos="0 0 0.01" mass="0.5" diaginertia="0.0003 0.0003 0.0004"/>
                  <geom name="flange_geom" type="cylinder" pos="0 0 0.01" size="0.035 0.01"/>

                  <!-- The tool: a 2.5 kg sensor head mounted on the flange (0.065 m from
                       the wrist centre), with a force/torque sensor at the flange, a probe
                       whose tip sphere is the TCP (0.13 m from the flange), a rangefinder
                       and a camera looking along the tool z axis. -->
                  <body name="tool" pos="0 0 0.02">
                    <inertial pos="0 0 0.05" mass="2.5" diaginertia="0.004 0.004 0.003"/>
                    <site name="ft_site" pos="0 0 0" size="0.01"/>
                    <geom name="ft_body" class="visual" type="cylinder" pos="0 0 0.02"
                          size="0.045 0.02"/>
                    <geom name="probe" class="visual" type="cylinder" pos="0 0 0.08"
                          size="0.008 0.04"/>
                    <geom name="tip" type="sphere" pos="0 0 0.13" size="0.01" contype="1"
                          conaffinity="0" friction="0.3 0.005 0.0001" solref="0.002 1"
                          solimp="0.95 0.99 0.001" rgba="0.2 0.2 0.2 1"/>
                    <site name="tcp" pos="0 0 0.13" size="0.005"/>
                    <site name="range_site" pos="-0.06 0 0.05" size="0.005"/>
                    <site name="camera_site" pos="0.06 0 0.05" size="0.005"/>
                    <geom name="camera_body" class="visual" type="box" pos="0.06 0 0.03"
                          size="0.015 0.015 0.02"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <pair geom1="tip" geom2="table"/>
  </contact>

  <!-- Torque limits are estimates (N m): J2 must hold the stretched arm with its payload
       (about 80 N m) with a margin. -->
  <actuator>
    <motor name="m1" joint="j1" ctrlrange="-150 150"/>
    <motor name="m2" joint="j2" ctrlrange="-200 200"/>
    <motor name="m3" joint="j3" ctrlrange="-100 100"/>
    <motor name="m4" joint="j4" ctrlrange="-30 30"/>
    <motor name="m5" joint="j5" ctrlrange="-30 30"/>
    <motor name="m6" joint="j6" ctrlrange="-15 15"/>
  </actuator>

  <sensor>
    <force name="ft_force" site="ft_site"/>
    <torque name="ft_torque" site="ft_site"/>
    <rangefinder name="range" site="range_site"/>
    <actuatorfrc name="tau1" actuator="m1"/>
    <actuatorfrc name="tau2" actuator="m2"/>
    <actuatorfrc name="tau3" actuator="m3"/>
    <actuatorfrc name="tau4" actuator="m4"/>
    <actuatorfrc name="tau5" actuator="m5"/>
    <actuatorfrc name="tau6" actuator="m6"/>
  </sensor>
</mujoco>
