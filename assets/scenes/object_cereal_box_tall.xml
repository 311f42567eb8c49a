<?xml version="1.0"?>
<!-- The robot cell with the cereal_box_tall from the object database (full-size set) standing at the table centre. -->
<graspsim name="object_cereal_box_tall">
  <include file="robot_cell.xml"/>
  <include file="../objects/cereal_box_tall.xml"/>
</graspsim>
