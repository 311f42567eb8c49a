<graspsim>
  <include file="l5.xml"/>
  <include file="l5.xml"/>
  <include file="l5.xml"/>
  <include file="l5.xml"/>
  <include file="l5.xml"/>
  <include file="l5.xml"/>
  <include file="l5.xml"/>
  <include file="l5.xml"/>
</graspsim>
