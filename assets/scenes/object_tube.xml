<?xml version="1.0"?>
<!-- The robot cell with the tube from the object database standing at the table centre. -->
<graspsim name="object_tube">
  <include file="robot_cell.xml"/>
  <include file="../objects/tube.xml"/>
</graspsim>
