<?xml version="1.0"?>
<!-- The robot cell with the tube_tall from the object database (full-size set) standing at the table centre. -->
<graspsim name="object_tube_tall">
  <include file="robot_cell.xml"/>
  <include file="../objects/tube_tall.xml"/>
</graspsim>
