<?xml version="1.0"?>
<!-- The robot cell with the cereal_box from the object database standing at the table centre. -->
<graspsim name="object_cereal_box">
  <include file="robot_cell.xml"/>
  <include file="../objects/cereal_box.xml"/>
</graspsim>
