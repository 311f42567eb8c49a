<?xml version="1.0"?>
<!-- The robot cell with the cup from the object database standing at the table centre. -->
<graspsim name="object_cup">
  <include file="robot_cell.xml"/>
  <include file="../objects/cup.xml"/>
</graspsim>
