<graspsim>
  <body name="a" kind="fixed"/>
  <body name="a" kind="fixed"/>
</graspsim>
