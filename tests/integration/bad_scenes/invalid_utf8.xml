<graspsim>
  <!-- the name below is Latin-1, not UTF-8 -->
  <body name="café" kind="fixed">
    <geom type="box" size="0.1 0.1 0.1"/>
  </body>
</graspsim>
