<graspsim>
  <include file="l4.xml"/>
  <include file="l4.xml"/>
  <include file="l4.xml"/>
  <include file="l4.xml"/>
  <include file="l4.xml"/>
  <include file="l4.xml"/>
  <include file="l4.xml"/>
  <include file="l4.xml"/>
</graspsim>
