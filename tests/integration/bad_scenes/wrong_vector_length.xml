<graspsim>
  <body name="a" kind="fixed" pos="0 0"/>
</graspsim>
