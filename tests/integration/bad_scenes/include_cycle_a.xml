<graspsim>
  <include file="include_cycle_b.xml"/>
</graspsim>
