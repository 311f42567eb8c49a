<graspsim>
  <body name="a" kind="fixed" parent="b"/>
</graspsim>
