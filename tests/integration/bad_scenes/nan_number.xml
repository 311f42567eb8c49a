<graspsim>
  <body name="a" kind="rigid" density="nan"><geom type="sphere" radius="0.1"/></body>
</graspsim>
