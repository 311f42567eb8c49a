<graspsim>
  <include file="/etc/passwd"/>
</graspsim>
