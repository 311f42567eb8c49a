<?xml version="1.0"?>
<!--
  Benchmark scene (bench/bench_hand.cc): the SDH mounted fixed, palm down, above the table, with a
  wooden block standing between its fingers. The hand starts open and closes on the block's two
  long faces (thumb on -x, the two fingers on +x, parallel grip). Raw Bullet, raw ODE, MuJoCo and
  graspsim all step this one compiled model.
-->
<graspsim name="bench_sdh_grasp">
  <include file="../assets/environment/table.xml"/>
  <frame name="sdh_mount" pos="0 0 0.30" rpy_deg="180 0 0"/>
  <include file="../assets/robots/sdh.xml" parent="sdh_mount"/>
  <body name="block" kind="rigid" material="wood" pos="-0.0095 0 0.06">
    <geom name="block_box" type="box" size="0.04 0.09 0.12"/>
  </body>
</graspsim>
