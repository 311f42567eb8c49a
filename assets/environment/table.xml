<?xml version="1.0"?>
<!--
  The work table. The world frame is the table frame T of the method: origin at the centre of the
  table top, z up. Grey and matte so that brightly coloured objects stand out for the camera.
  The pedestal beside it carries the LWA3 (see the default scene for where the arm is mounted).
-->
<graspsim name="table">
  <body name="table" kind="fixed" material="wood">
    <geom name="table_top" type="box" size="0.7 0.7 0.04" pos="0 0 -0.02" color="0.55 0.55 0.55"/>
    <geom name="table_frame" type="box" size="0.66 0.66 0.71" pos="0 0 -0.395" color="0.35 0.35 0.35"/>
  </body>
  <body name="arm_pedestal" kind="fixed" material="steel">
    <geom name="arm_pedestal_column" type="box" size="0.16 0.16 0.85" pos="-0.45 0 -0.325" color="0.3 0.3 0.3"/>
    <frame name="arm_mount" pos="-0.45 0 0.10"/>
  </body>
</graspsim>
