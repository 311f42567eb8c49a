<graspsim>
  <body name="wedge" kind="fixed">
    <geom type="mesh" file="../meshes/wedge_mm.stl" scale="0.001"/>
  </body>
</graspsim>
