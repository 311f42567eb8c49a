<robot name="joint_cycle">
  <link name="base"/>
  <link name="a"/>
  <link name="b"/>
  <joint name="base_a" type="fixed"><parent link="base"/><child link="a"/></joint>
  <joint name="a_b" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="b_a" type="fixed"><parent link="b"/><child link="a"/></joint>
</robot>
