<?xml version="1.0"?>
<!-- The default scene: the robot cell with the soda can standing near the table centre. -->
<graspsim name="default">
  <include file="robot_cell.xml"/>
  <include file="../objects/soda_can.xml" pos="0.02 -0.01 0"/>
</graspsim>
