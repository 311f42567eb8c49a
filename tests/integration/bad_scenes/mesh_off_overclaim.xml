<graspsim>
  <body name="m" kind="fixed">
    <geom type="mesh" file="../meshes/off_overclaim.off"/>
  </body>
</graspsim>
