<?xml version="1.0"?>
<!-- The robot cell with the snack_can from the object database (full-size set) standing at the table centre. -->
<graspsim name="object_snack_can">
  <include file="robot_cell.xml"/>
  <include file="../objects/snack_can.xml"/>
</graspsim>
