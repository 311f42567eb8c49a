<graspsim>
  <body name="a" kind="fixed">
    <geom type="mesh" file="broken_mesh.stl"/>
  </body>
</graspsim>
