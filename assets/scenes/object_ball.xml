<?xml version="1.0"?>
<!-- The robot cell with the ball from the object database standing at the table centre. -->
<graspsim name="object_ball">
  <include file="robot_cell.xml"/>
  <include file="../objects/ball.xml"/>
</graspsim>
