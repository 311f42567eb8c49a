<graspsim>
  <contact a="rubber" b="plastic" friction="-0.3"/>
</graspsim>
