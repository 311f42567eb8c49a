<?xml version="1.0"?>
<!-- written by graspsim export --urdf (docs/export-import.md) -->
<robot name="lwa3">
  <link name="lwa3_link1_world" />
  <link name="lwa3_link1">
    <graspsim kind="kinematic" material="aluminum" />
    <inertial>
      <origin xyz="0 0 0.12000000000000001" rpy="0 0 0" />
      <mass value="5.9907000000000004" />
      <inertia ixx="0.035180760168749999" ixy="0" ixz="0" iyy="0.035180760168749999" iyz="0" izz="0.012850800337500003" />
    </inertial>
    <visual name="lwa3_link1_tube">
      <origin xyz="0 0 0.12" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.065500000000000003" length="0.23999999999999999" />
      </geometry>
      <material name="rgba 0.2 0.35 0.7 1">
        <color rgba="0.2 0.35 0.7 1" />
      </material>
    </visual>
    <collision name="lwa3_link1_tube">
      <origin xyz="0 0 0.12" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.065500000000000003" length="0.23999999999999999" />
      </geometry>
    </collision>
  </link>
  <link name="lwa3_link2">
    <graspsim kind="kinematic" material="aluminum" />
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="5.7348999999999997" />
      <inertia ixx="0.0098416618900000006" ixy="0" ixz="0" iyy="0.0098416618900000006" iyz="0" izz="0.0098416618900000006" />
    </inertial>
    <visual name="lwa3_link2_module">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.065500000000000003" />
      </geometry>
      <material name="rgba 0.8 0.8 0.82 1">
        <color rgba="0.8 0.8 0.82 1" />
      </material>
    </visual>
    <collision name="lwa3_link2_module">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.065500000000000003" />
      </geometry>
    </collision>
  </link>
  <link name="lwa3_link3">
    <graspsim kind="kinematic" material="aluminum" />
    <inertial>
      <origin xyz="0 0 0.16400000000000001" rpy="0 0 0" />
      <mass value="4.2146999999999997" />
      <inertia ixx="0.017353324800000004" ixy="0" ixz="0" iyy="0.017353324800000004" iyz="0" izz="0.0066086496000000005" />
    </inertial>
    <visual name="lwa3_link3_tube">
      <origin xyz="0 0 0.16400000000000001" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.056000000000000001" length="0.20000000000000001" />
      </geometry>
      <material name="rgba 0.2 0.35 0.7 1">
        <color rgba="0.2 0.35 0.7 1" />
      </material>
    </visual>
    <collision name="lwa3_link3_tube">
      <origin xyz="0 0 0.16400000000000001" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.056000000000000001" length="0.20000000000000001" />
      </geometry>
    </collision>
  </link>
  <link name="lwa3_link4">
    <graspsim kind="kinematic" material="aluminum" />
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="3.6698" />
      <inertia ixx="0.0046033971199999999" ixy="0" ixz="0" iyy="0.0046033971199999999" iyz="0" izz="0.0046033971199999999" />
    </inertial>
    <visual name="lwa3_link4_module">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.056000000000000001" />
      </geometry>
      <material name="rgba 0.8 0.8 0.82 1">
        <color rgba="0.8 0.8 0.82 1" />
      </material>
    </visual>
    <collision name="lwa3_link4_module">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.056000000000000001" />
      </geometry>
    </collision>
  </link>
  <link name="lwa3_link5">
    <graspsim kind="kinematic" material="aluminum" />
    <inertial>
      <origin xyz="0 0 0.13800000000000001" rpy="0 0 0" />
      <mass value="2.3132999999999999" />
      <inertia ixx="0.0067423056250000002" ixy="0" ixz="0" iyy="0.0067423056250000002" iyz="0" izz="0.0023422162499999993" />
    </inertial>
    <visual name="lwa3_link5_tube">
      <origin xyz="0 0 0.13800000000000001" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.044999999999999998" length="0.17000000000000001" />
      </geometry>
      <material name="rgba 0.2 0.35 0.7 1">
        <color rgba="0.2 0.35 0.7 1" />
      </material>
    </visual>
    <collision name="lwa3_link5_tube">
      <origin xyz="0 0 0.13800000000000001" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.044999999999999998" length="0.17000000000000001" />
      </geometry>
    </collision>
  </link>
  <link name="lwa3_link6">
    <graspsim kind="kinematic" material="aluminum" />
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="2.0579000000000001" />
      <inertia ixx="0.0016668990000000001" ixy="0" ixz="0" iyy="0.0016668990000000001" iyz="0" izz="0.0016668990000000001" />
    </inertial>
    <visual name="lwa3_link6_module">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.044999999999999998" />
      </geometry>
      <material name="rgba 0.8 0.8 0.82 1">
        <color rgba="0.8 0.8 0.82 1" />
      </material>
    </visual>
    <collision name="lwa3_link6_module">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.044999999999999998" />
      </geometry>
    </collision>
  </link>
  <link name="lwa3_link7">
    <graspsim kind="kinematic" material="aluminum" />
    <inertial>
      <origin xyz="0 0 0.15740000000000001" rpy="0 0 0" />
      <mass value="1.1202000000000001" />
      <inertia ixx="0.0028378400000000003" ixy="0" ixz="0" iyy="0.0028378400000000003" iyz="0" izz="0.00089616000000000001" />
    </inertial>
    <visual name="lwa3_link7_tube">
      <origin xyz="0 0 0.15740000000000001" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.040000000000000001" length="0.16" />
      </geometry>
      <material name="rgba 0.2 0.35 0.7 1">
        <color rgba="0.2 0.35 0.7 1" />
      </material>
    </visual>
    <collision name="lwa3_link7_tube">
      <origin xyz="0 0 0.15740000000000001" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.040000000000000001" length="0.16" />
      </geometry>
    </collision>
  </link>
  <joint name="lwa3_j2" type="revolute">
    <origin xyz="0 0 0.29999999999999999" rpy="0 0 0" />
    <parent link="lwa3_link1" />
    <child link="lwa3_link2" />
    <axis xyz="0 1 0" />
    <limit lower="-1.97" upper="1.97" effort="370" velocity="2" />
    <graspsim acceleration="4" />
  </joint>
  <joint name="lwa3_j3" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="lwa3_link2" />
    <child link="lwa3_link3" />
    <axis xyz="0 0 1" />
    <limit lower="-6.25" upper="6.25" effort="176" velocity="2" />
    <graspsim acceleration="4" />
  </joint>
  <joint name="lwa3_j4" type="revolute">
    <origin xyz="0 0 0.32800000000000001" rpy="0 0 0" />
    <parent link="lwa3_link3" />
    <child link="lwa3_link4" />
    <axis xyz="0 1 0" />
    <limit lower="-1.97" upper="1.97" effort="176" velocity="2" />
    <graspsim acceleration="4" />
  </joint>
  <joint name="lwa3_j5" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="lwa3_link4" />
    <child link="lwa3_link5" />
    <axis xyz="0 0 1" />
    <limit lower="-6.25" upper="6.25" effort="41.600000000000001" velocity="2" />
    <graspsim acceleration="4" />
  </joint>
  <joint name="lwa3_j6" type="revolute">
    <origin xyz="0 0 0.27650000000000008" rpy="0 0 0" />
    <parent link="lwa3_link5" />
    <child link="lwa3_link6" />
    <axis xyz="0 1 0" />
    <limit lower="-1.97" upper="1.97" effort="20.100000000000001" velocity="2" />
    <graspsim acceleration="4" />
  </joint>
  <joint name="lwa3_j7" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="lwa3_link6" />
    <child link="lwa3_link7" />
    <axis xyz="0 0 1" />
    <limit lower="-6.25" upper="6.25" effort="9.5999999999999996" velocity="2" />
    <graspsim acceleration="4" />
  </joint>
  <link name="lwa3_flange" />
  <joint name="lwa3_flange_weld" type="fixed">
    <origin xyz="0 0 0.2374" rpy="0 0 0" />
    <parent link="lwa3_link7" />
    <child link="lwa3_flange" />
  </joint>
  <joint name="lwa3_j1" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="lwa3_link1_world" />
    <child link="lwa3_link1" />
    <axis xyz="0 0 1" />
    <limit lower="-6.25" upper="6.25" effort="370" velocity="2" />
    <graspsim acceleration="4" />
  </joint>
</robot>
