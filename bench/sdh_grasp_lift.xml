<?xml version="1.0"?>
<!--
  Close-lift-hold scene (bench/bench_lift.cc): bench/sdh_grasp.xml with the SDH's palm on a
  floating frame instead of a welded mount, so the program can move it: the hand closes on the
  wooden block, lifts it 10 cm at 5 cm/s and holds it. Raw MuJoCo and graspsim step this one
  compiled model.
-->
<graspsim name="bench_sdh_grasp_lift">
  <include file="../assets/environment/table.xml"/>
  <include file="../assets/robots/sdh.xml" pos="0 0 0.30" rpy_deg="180 0 0"/>
  <body name="block" kind="rigid" material="wood" pos="-0.0095 0 0.06">
    <geom name="block_box" type="box" size="0.04 0.09 0.12"/>
  </body>
</graspsim>
