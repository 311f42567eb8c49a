<robot name="missing_parent">
  <link name="base"/>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="shoulder" type="revolute">
    <parent link="bsae"/><child link="arm"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
