<graspsim>
  <body name="a" kind="rigid">
    <inertial mass="-1" inertia="1 1 1"/>
  </body>
</graspsim>
