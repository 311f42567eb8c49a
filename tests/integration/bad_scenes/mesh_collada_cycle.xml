<graspsim>
  <body name="m" kind="fixed">
    <geom type="mesh" file="../meshes/collada_self_instance.dae"/>
  </body>
</graspsim>
