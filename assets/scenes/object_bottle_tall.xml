<?xml version="1.0"?>
<!-- The robot cell with the bottle_tall from the object database (full-size set) standing at the table centre. -->
<graspsim name="object_bottle_tall">
  <include file="robot_cell.xml"/>
  <include file="../objects/bottle_tall.xml"/>
</graspsim>
