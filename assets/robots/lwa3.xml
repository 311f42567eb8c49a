<?xml version="1.0"?>
<!--
  Schunk LWA3, 7 DOF, in the "lwa_extended" configuration (ROS URDF lwa_extended):
  spherical shoulder (j1 yaw, j2 pitch, j3 roll), elbow pitch j4, spherical wrist (j5 roll,
  j6 pitch, j7 roll). Link lengths: base to shoulder 0.30, upper arm 0.328, forearm 0.2765,
  wrist (j6) to flange 0.2374; all DH offsets a_i = 0. Limits: rolls +-6.25 rad, pitches
  +-1.97 rad, 2 rad/s (URDF). Masses are the URDF's commented real values (ROS URDF).

  Frame convention differs from the URDF only in where zero is: at q = 0 the arm stands straight
  up along its base z. Links are kinematic (the arm is position controlled and stiff compared to
  what it touches); geometry is cylinders and spheres of the module diameters (URDF meshes).
  The flange frame lwa3_flange has z pointing out of the flange: mount the hand there.
-->
<graspsim name="lwa3">
  <device name="lwa3">
    <body name="lwa3_link1" kind="kinematic" material="aluminum" mass="5.9907">
      <joint name="lwa3_j1" type="revolute" axis="0 0 1" lower="-6.25" upper="6.25" velocity="2" acceleration="4" effort="370"/>
      <geom name="lwa3_link1_tube" type="cylinder" radius="0.0655" length="0.24" pos="0 0 0.12" color="0.2 0.35 0.7"/>
      <body name="lwa3_link2" kind="kinematic" pos="0 0 0.30" material="aluminum" mass="5.7349">
        <joint name="lwa3_j2" type="revolute" axis="0 1 0" lower="-1.97" upper="1.97" velocity="2" acceleration="4" effort="370"/>
        <geom name="lwa3_link2_module" type="sphere" radius="0.0655" color="0.8 0.8 0.82"/>
        <body name="lwa3_link3" kind="kinematic" material="aluminum" mass="4.2147">
          <joint name="lwa3_j3" type="revolute" axis="0 0 1" lower="-6.25" upper="6.25" velocity="2" acceleration="4" effort="176"/>
          <geom name="lwa3_link3_tube" type="cylinder" radius="0.056" length="0.2" pos="0 0 0.164" color="0.2 0.35 0.7"/>
          <body name="lwa3_link4" kind="kinematic" pos="0 0 0.328" material="aluminum" mass="3.6698">
            <joint name="lwa3_j4" type="revolute" axis="0 1 0" lower="-1.97" upper="1.97" velocity="2" acceleration="4" effort="176"/>
            <geom name="lwa3_link4_module" type="sphere" radius="0.056" color="0.8 0.8 0.82"/>
            <body name="lwa3_link5" kind="kinematic" material="aluminum" mass="2.3133">
              <joint name="lwa3_j5" type="revolute" axis="0 0 1" lower="-6.25" upper="6.25" velocity="2" acceleration="4" effort="41.6"/>
              <geom name="lwa3_link5_tube" type="cylinder" radius="0.045" length="0.17" pos="0 0 0.138" color="0.2 0.35 0.7"/>
              <body name="lwa3_link6" kind="kinematic" pos="0 0 0.2765" material="aluminum" mass="2.0579">
                <joint name="lwa3_j6" type="revolute" axis="0 1 0" lower="-1.97" upper="1.97" velocity="2" acceleration="4" effort="20.1"/>
                <geom name="lwa3_link6_module" type="sphere" radius="0.045" color="0.8 0.8 0.82"/>
                <body name="lwa3_link7" kind="kinematic" material="aluminum" mass="1.1202">
                  <joint name="lwa3_j7" type="revolute" axis="0 0 1" lower="-6.25" upper="6.25" velocity="2" acceleration="4" effort="9.6"/>
                  <geom name="lwa3_link7_tube" type="cylinder" radius="0.04" length="0.16" pos="0 0 0.1574" color="0.2 0.35 0.7"/>
                  <frame name="lwa3_flange" pos="0 0 0.2374"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </device>
</graspsim>
