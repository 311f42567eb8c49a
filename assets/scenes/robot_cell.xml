<?xml version="1.0"?>
<!--
  The robot cell without an object: table, overhead camera, LWA3 on its pedestal, SDH on the
  flange. Object scenes include this file and add one object.
-->
<graspsim name="robot_cell">
  <include file="../environment/table.xml"/>
  <include file="../environment/overhead_camera.xml"/>
  <include file="../robots/lwa3.xml" parent="arm_mount"/>
  <include file="../robots/sdh.xml" parent="lwa3_flange"/>
</graspsim>
