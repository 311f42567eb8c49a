<?xml version="1.0"?>
<!--
  The single overhead camera of the method: 640x480 pinhole 1.0 m above the table centre,
  looking straight down (camera frame: z along the view, x right, y down, as in OpenCV).
  rpy (pi, 0, 0) turns z down; image x runs along world +x, image y along world -y.
  fovy 0.6 rad sees about 0.62 m x 0.83 m of the table: ~1.3 mm per pixel.
-->
<graspsim name="overhead_camera">
  <frame name="camera_mount" pos="0 0 1.0" rpy="3.14159265358979 0 0">
    <sensor name="overhead" kind="camera" width="640" height="480" fovy="0.6" near="0.1" far="3.0"/>
  </frame>
</graspsim>
