<robot name="negative_mass">
  <link name="base">
    <inertial>
      <mass value="-2"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
</robot>
