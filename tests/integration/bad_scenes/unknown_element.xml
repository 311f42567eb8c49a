<graspsim>
  <robot name="x"/>
</graspsim>
