<graspsim>
  <body name="a" kind="fixed" pos="0 0 1,5"/>
</graspsim>
