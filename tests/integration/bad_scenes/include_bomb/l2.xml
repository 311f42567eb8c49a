<graspsim>
  <include file="l3.xml"/>
  <include file="l3.xml"/>
  <include file="l3.xml"/>
  <include file="l3.xml"/>
  <include file="l3.xml"/>
  <include file="l3.xml"/>
  <include file="l3.xml"/>
  <include file="l3.xml"/>
</graspsim>
