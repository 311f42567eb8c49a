<graspsim>
  <include file="l7.xml"/>
  <include file="l7.xml"/>
  <include file="l7.xml"/>
  <include file="l7.xml"/>
  <include file="l7.xml"/>
  <include file="l7.xml"/>
  <include file="l7.xml"/>
  <include file="l7.xml"/>
</graspsim>
