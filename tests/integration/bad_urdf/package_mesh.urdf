<robot name="package_mesh">
  <link name="base">
    <collision><geometry><mesh filename="package://schunk_description/meshes/palm.stl"/></geometry></collision>
  </link>
</robot>
