<?xml version="1.0"?>
<!--
  Every sampled sensor kind on one bench (docs/scene-format.md "sensor"): the SDH palm down on a
  kinematic mount 0.30 m above the table, a rod (4 cm across, 14 cm tall) under it that reaches
  between the fingers. On the palm a 1D range
  sensor and a line scanner look along the palm normal (down, between the fingers); a 3D scanner
  looks down from 0.8 m; each distal link carries a switch that is on while it touches the rod.
  `graspsim sim` records all four kinds, e.g. closing the hand (centric) on the rod:
    graspsim sim assets/scenes/sensor_bench.xml --out out/sensor_bench --duration 2.5 \
      --set sdh_knuckle=1.0472 --move sdh_f1_proximal_joint=1.2 --move sdh_f2_proximal_joint=1.2 \
      --move sdh_thumb_proximal_joint=1.2
  then `graspsim serve out/sensor_bench` shows it.
-->
<graspsim name="sensor_bench">
  <include file="../environment/table.xml"/>
  <frame name="hand_mount" pos="0 0 0.30" rpy="3.14159265358979 0 0"/>
  <include file="../robots/sdh.xml" parent="hand_mount"/>
  <body name="rod" kind="fixed" material="plastic">
    <geom type="cylinder" radius="0.02" length="0.14" pos="0 0 0.07" color="#d08030"/>
  </body>
  <sensor name="palm_range" kind="range1d" parent="sdh_palm" pos="0.01 0 0.075" max_range="1.0" rate="100"/>
  <sensor name="palm_line" kind="line_scanner" parent="sdh_palm" pos="0 0 0.075" rays="61" fov="1.2" max_range="1.0" rate="30"/>
  <frame name="scanner_mount" pos="0 0 0.8" rpy="3.14159265358979 0 0">
    <sensor name="overhead_scan" kind="scanner3d" width="40" height="30" fov_x="0.8" fov_y="0.6" max_range="2.0" rate="10"/>
  </frame>
  <sensor name="f1_tip" kind="switch" parent="sdh_f1_distal" pos="0.014 0 0.04" target="rod" rate="100"/>
  <sensor name="f2_tip" kind="switch" parent="sdh_f2_distal" pos="0.014 0 0.04" target="rod" rate="100"/>
  <sensor name="thumb_tip" kind="switch" parent="sdh_thumb_distal" pos="0.014 0 0.04" target="rod" rate="100"/>
</graspsim>
