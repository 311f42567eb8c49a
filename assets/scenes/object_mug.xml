<?xml version="1.0"?>
<!-- The robot cell with the mug from the object database standing at the table centre. -->
<graspsim name="object_mug">
  <include file="robot_cell.xml"/>
  <include file="../objects/mug.xml"/>
</graspsim>
