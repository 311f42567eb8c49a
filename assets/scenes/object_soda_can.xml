<?xml version="1.0"?>
<!-- The robot cell with the soda_can from the object database standing at the table centre. -->
<graspsim name="object_soda_can">
  <include file="robot_cell.xml"/>
  <include file="../objects/soda_can.xml"/>
</graspsim>
