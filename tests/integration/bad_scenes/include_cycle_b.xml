<graspsim>
  <include file="include_cycle_a.xml"/>
</graspsim>
