<graspsim>
  <body name="a" kind="rigid" density="1000" density="-5">
    <geom type="box" size="0.1 0.1 0.1"/>
  </body>
</graspsim>
