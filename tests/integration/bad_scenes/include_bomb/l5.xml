<graspsim>
  <include file="l6.xml"/>
  <include file="l6.xml"/>
  <include file="l6.xml"/>
  <include file="l6.xml"/>
  <include file="l6.xml"/>
  <include file="l6.xml"/>
  <include file="l6.xml"/>
  <include file="l6.xml"/>
</graspsim>
