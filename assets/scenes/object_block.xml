<?xml version="1.0"?>
<!-- The robot cell with the block from the object database standing at the table centre. -->
<graspsim name="object_block">
  <include file="robot_cell.xml"/>
  <include file="../objects/block.xml"/>
</graspsim>
