<?xml version="1.0"?>
<!-- The robot cell with the spray_bottle_tall from the object database (full-size set) standing at the table centre. -->
<graspsim name="object_spray_bottle_tall">
  <include file="robot_cell.xml"/>
  <include file="../objects/spray_bottle_tall.xml"/>
</graspsim>
