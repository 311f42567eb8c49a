<graspsim>
  <body name="a" kind="fixed" colour="red"/>
</graspsim>
