<robot name="nan_number">
  <link name="base"/>
  <link name="arm"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <joint name="shoulder" type="fixed">
    <origin xyz="0 nan 0.1"/>
    <parent link="base"/><child link="arm"/>
  </joint>
</robot>
