<graspsim>
  <include file="l1.xml"/>
  <include file="l1.xml"/>
  <include file="l1.xml"/>
  <include file="l1.xml"/>
  <include file="l1.xml"/>
  <include file="l1.xml"/>
  <include file="l1.xml"/>
  <include file="l1.xml"/>
</graspsim>
