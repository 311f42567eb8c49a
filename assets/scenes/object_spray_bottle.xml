<?xml version="1.0"?>
<!-- The robot cell with the spray_bottle from the object database standing at the table centre. -->
<graspsim name="object_spray_bottle">
  <include file="robot_cell.xml"/>
  <include file="../objects/spray_bottle.xml"/>
</graspsim>
