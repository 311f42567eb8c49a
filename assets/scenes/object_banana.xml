<?xml version="1.0"?>
<!-- The robot cell with the banana from the object database standing at the table centre. -->
<graspsim name="object_banana">
  <include file="robot_cell.xml"/>
  <include file="../objects/banana.xml"/>
</graspsim>
