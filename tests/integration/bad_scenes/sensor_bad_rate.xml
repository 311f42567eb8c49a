<graspsim>
  <body name="probe" kind="fixed"><geom type="sphere" radius="0.01"/>
    <sensor name="ranger" kind="range1d" rate="0"/>
  </body>
</graspsim>
