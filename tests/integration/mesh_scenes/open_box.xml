<graspsim>
  <!-- A rigid body whose mesh stays open after repair: its inertia comes from the convex hull. -->
  <body name="box" kind="rigid" density="500">
    <geom name="shell" type="mesh" file="../meshes/box_open_top_mm.off" fit="0.09"/>
  </body>
</graspsim>
