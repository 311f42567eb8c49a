<graspsim>
  <body name="a" kind="fixed">
    <geom type="cylinder" radius="0" length="1"/>
  </body>
</graspsim>
