<?xml version="1.0"?>
<!-- The robot cell with the bottle from the object database standing at the table centre. -->
<graspsim name="object_bottle">
  <include file="robot_cell.xml"/>
  <include file="../objects/bottle.xml"/>
</graspsim>
