<?xml version="1.0"?>
<!--
  Schunk Dextrous Hand (SDH), 7 DOF, with six Weiss DSA 9205-type tactile pads.
  Sources (public): kinematics and link masses from the ROS URDF (ipa320/schunk_modular_robotics,
  schunk_description/urdf/sdh), joint limits and speeds from Schunk's SDHLibrary-CPP (sdh/sdh.cpp),
  pad layout from the Weiss DSA 9205 pads as SDHLibrary (sdh/dsa.cpp) and RobWorkSim's SDH model
  place them, torques and materials from RobWorkSim's SDH dynamics files. assets/README.md lists them.

  Frame sdh_palm: origin at the mounting face, z out of the palm along the fingers. The thumb sits
  on -x, the two rotating fingers on +x. Positive flexion closes every finger; each link's +x face
  is its grasping face, where the pad housing box and the pad sit.
  Knuckle angle sdh_knuckle: 0 = parallel grip, pi/3 = centric (ball) grip, pi/2 = the two
  rotating fingers facing each other. Finger f2 mirrors f1 (axis -z, gain 1).

  Link geometry is primitive (capsule r 14 mm per link, a flat box housing on the grasp face)
  sized from the URDF mesh bounds. The palm is kinematic: it follows the arm flange.
  Include with parent="<flange frame>" to mount it.
-->
<graspsim name="sdh">
  <device name="sdh">
    <body name="sdh_palm" kind="kinematic" material="plastic">
      <inertial mass="1.0288" com="0 0 0.0386" inertia="1.1896e-3 1.1889e-3 1.5636e-3"/>
      <geom name="sdh_palm_shell" type="cylinder" radius="0.06" length="0.0745" pos="0 0 0.03725" color="0.3 0.3 0.33"/>
      <!-- Centre between the finger bases at the proximal-axis height, and the RobWork/URDF grasp frame. -->
      <frame name="sdh_center" pos="0 0 0.091"/>
      <frame name="sdh_grasp" pos="0 0 0.15"/>
      <!-- Finger f1: base rotates about the palm normal (knuckle). -->
      <body name="sdh_f1_base" kind="rigid" pos="0.01905 0.033 0.0745" rpy_deg="0 0 180" material="plastic" mass="0.047">
        <joint name="sdh_knuckle" type="revolute" axis="0 0 1" lower="0" upper="1.5708" velocity="1.396" acceleration="87.27" effort="2.1"/>
        <geom name="sdh_f1_base_disc" type="cylinder" radius="0.0195" length="0.0165" pos="0 0 0.00825" color="0.25 0.25 0.28"/>
        <body name="sdh_f1_proximal" kind="rigid" pos="0 0 0.0165" material="plastic" mass="0.167">
          <joint name="sdh_f1_proximal_joint" type="revolute" axis="0 1 0" lower="-1.5708" upper="1.5708" velocity="1.745" acceleration="6.981" effort="2.1"/>
          <geom name="sdh_f1_proximal_link" type="capsule" radius="0.014" length="0.0865" pos="0 0 0.04325" color="0.62 0.62 0.66"/>
          <geom name="sdh_f1_proximal_face" type="box" size="0.0153 0.024 0.0476" pos="0.00765 0 0.0435" color="0.15 0.15 0.15"/>
          <sensor name="sdh_f1_proximal_pad" kind="tactile" pos="0.0153 0 0.0435" rpy_deg="180 -90 0" rows="14" cols="6" pitch="0.0034"/>
          <body name="sdh_f1_distal" kind="rigid" pos="0 0 0.0865" material="rubber" mass="0.0929">
            <joint name="sdh_f1_distal_joint" type="revolute" axis="0 1 0" lower="-1.5708" upper="1.5708" velocity="1.745" acceleration="26.18" effort="1.4"/>
            <geom name="sdh_f1_distal_link" type="capsule" radius="0.014" length="0.0545" pos="0 0 0.02725" color="0.62 0.62 0.66"/>
            <geom name="sdh_f1_distal_face" type="box" size="0.0148 0.024 0.0442" pos="0.0074 0 0.0391" color="0.15 0.15 0.15"/>
            <sensor name="sdh_f1_distal_pad" kind="tactile" pos="0.0148 0 0.0391" rpy_deg="180 -90 0" rows="13" cols="6" pitch="0.0034"/>
            <frame name="sdh_f1_tip" pos="0 0 0.0685"/>
          </body>
        </body>
      </body>
      <!-- Finger f2: base rotates about the palm normal (knuckle). -->
      <body name="sdh_f2_base" kind="rigid" pos="0.01905 -0.033 0.0745" rpy_deg="0 0 180" material="plastic" mass="0.047">
        <joint name="sdh_knuckle_mirror" type="revolute" axis="0 0 -1" lower="0" upper="1.5708" velocity="1.396" acceleration="87.27" effort="2.1" mimic="sdh_knuckle" gain="1" offset="0"/>
        <geom name="sdh_f2_base_disc" type="cylinder" radius="0.0195" length="0.0165" pos="0 0 0.00825" color="0.25 0.25 0.28"/>
        <body name="sdh_f2_proximal" kind="rigid" pos="0 0 0.0165" material="plastic" mass="0.167">
          <joint name="sdh_f2_proximal_joint" type="revolute" axis="0 1 0" lower="-1.5708" upper="1.5708" velocity="1.745" acceleration="6.981" effort="2.1"/>
          <geom name="sdh_f2_proximal_link" type="capsule" radius="0.014" length="0.0865" pos="0 0 0.04325" color="0.62 0.62 0.66"/>
          <geom name="sdh_f2_proximal_face" type="box" size="0.0153 0.024 0.0476" pos="0.00765 0 0.0435" color="0.15 0.15 0.15"/>
          <sensor name="sdh_f2_proximal_pad" kind="tactile" pos="0.0153 0 0.0435" rpy_deg="180 -90 0" rows="14" cols="6" pitch="0.0034"/>
          <body name="sdh_f2_distal" kind="rigid" pos="0 0 0.0865" material="rubber" mass="0.0929">
            <joint name="sdh_f2_distal_joint" type="revolute" axis="0 1 0" lower="-1.5708" upper="1.5708" velocity="1.745" acceleration="26.18" effort="1.4"/>
            <geom name="sdh_f2_distal_link" type="capsule" radius="0.014" length="0.0545" pos="0 0 0.02725" color="0.62 0.62 0.66"/>
            <geom name="sdh_f2_distal_face" type="box" size="0.0148 0.024 0.0442" pos="0.0074 0 0.0391" color="0.15 0.15 0.15"/>
            <sensor name="sdh_f2_distal_pad" kind="tactile" pos="0.0148 0 0.0391" rpy_deg="180 -90 0" rows="13" cols="6" pitch="0.0034"/>
            <frame name="sdh_f2_tip" pos="0 0 0.0685"/>
          </body>
        </body>
      </body>
      <!-- Finger thumb: base fixed to the palm (the thumb does not rotate). -->
      <body name="sdh_thumb_base" kind="kinematic" pos="-0.03811 0 0.0745" rpy_deg="0 0 0" material="plastic" mass="0.047">
        <geom name="sdh_thumb_base_disc" type="cylinder" radius="0.0195" length="0.0165" pos="0 0 0.00825" color="0.25 0.25 0.28"/>
        <body name="sdh_thumb_proximal" kind="rigid" pos="0 0 0.0165" material="plastic" mass="0.167">
          <joint name="sdh_thumb_proximal_joint" type="revolute" axis="0 1 0" lower="-1.5708" upper="1.5708" velocity="1.745" acceleration="6.981" effort="2.1"/>
          <geom name="sdh_thumb_proximal_link" type="capsule" radius="0.014" length="0.0865" pos="0 0 0.04325" color="0.62 0.62 0.66"/>
          <geom name="sdh_thumb_proximal_face" type="box" size="0.0153 0.024 0.0476" pos="0.00765 0 0.0435" color="0.15 0.15 0.15"/>
          <sensor name="sdh_thumb_proximal_pad" kind="tactile" pos="0.0153 0 0.0435" rpy_deg="180 -90 0" rows="14" cols="6" pitch="0.0034"/>
          <body name="sdh_thumb_distal" kind="rigid" pos="0 0 0.0865" material="rubber" mass="0.0929">
            <joint name="sdh_thumb_distal_joint" type="revolute" axis="0 1 0" lower="-1.5708" upper="1.5708" velocity="1.745" acceleration="26.18" effort="1.4"/>
            <geom name="sdh_thumb_distal_link" type="capsule" radius="0.014" length="0.0545" pos="0 0 0.02725" color="0.62 0.62 0.66"/>
            <geom name="sdh_thumb_distal_face" type="box" size="0.0148 0.024 0.0442" pos="0.0074 0 0.0391" color="0.15 0.15 0.15"/>
            <sensor name="sdh_thumb_distal_pad" kind="tactile" pos="0.0148 0 0.0391" rpy_deg="180 -90 0" rows="13" cols="6" pitch="0.0034"/>
            <frame name="sdh_thumb_tip" pos="0 0 0.0685"/>
          </body>
        </body>
      </body>
    </body>
  </device>
</graspsim>
