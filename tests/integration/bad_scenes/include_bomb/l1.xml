<graspsim>
  <include file="l2.xml"/>
  <include file="l2.xml"/>
  <include file="l2.xml"/>
  <include file="l2.xml"/>
  <include file="l2.xml"/>
  <include file="l2.xml"/>
  <include file="l2.xml"/>
  <include file="l2.xml"/>
</graspsim>
