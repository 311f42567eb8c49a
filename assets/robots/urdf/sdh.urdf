<?xml version="1.0"?>
<!-- written by graspsim export --urdf (docs/export-import.md) -->
<robot name="sdh">
  <link name="sdh_palm">
    <graspsim kind="kinematic" material="plastic" />
    <inertial>
      <origin xyz="0 0 0.038600000000000002" rpy="0 0 0" />
      <mass value="1.0287999999999999" />
      <inertia ixx="0.0011896000000000001" ixy="0" ixz="0" iyy="0.0011888999999999999" iyz="0" izz="0.0015636000000000001" />
    </inertial>
    <visual name="sdh_palm_shell">
      <origin xyz="0 0 0.037249999999999998" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.059999999999999998" length="0.074499999999999997" />
      </geometry>
      <material name="rgba 0.3 0.3 0.33 1">
        <color rgba="0.3 0.3 0.33 1" />
      </material>
    </visual>
    <collision name="sdh_palm_shell">
      <origin xyz="0 0 0.037249999999999998" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.059999999999999998" length="0.074499999999999997" />
      </geometry>
    </collision>
  </link>
  <link name="sdh_f1_base">
    <graspsim kind="rigid" material="plastic" />
    <inertial>
      <origin xyz="0 0 0.0082500000000000004" rpy="0 0 0" />
      <mass value="0.047" />
      <inertia ixx="5.5342499999999996e-06" ixy="0" ixz="0" iyy="5.5342499999999996e-06" iyz="0" izz="8.9358750000000002e-06" />
    </inertial>
    <visual name="sdh_f1_base_disc">
      <origin xyz="0 0 0.0082500000000000004" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0195" length="0.016500000000000001" />
      </geometry>
      <material name="rgba 0.25 0.25 0.28 1">
        <color rgba="0.25 0.25 0.28 1" />
      </material>
    </visual>
    <collision name="sdh_f1_base_disc">
      <origin xyz="0 0 0.0082500000000000004" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0195" length="0.016500000000000001" />
      </geometry>
    </collision>
  </link>
  <link name="sdh_f1_proximal">
    <graspsim kind="rigid" material="plastic" />
    <inertial>
      <origin xyz="0.0016259705011203028 0 0.043303136290886286" rpy="0 0 0" />
      <mass value="0.16700000000000001" />
      <inertia ixx="0.00013724148037245776" ixy="0" ixz="-5.3455795487924994e-08" iyy="0.00013786588522131252" iyz="0" izz="1.6461919228388195e-05" />
    </inertial>
    <visual name="sdh_f1_proximal_link">
      <origin xyz="0 0 0.043249999999999997" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.014" length="0.086499999999999994" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_f1_proximal_link">
      <origin xyz="0 0 0.043249999999999997" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.014" length="0.086499999999999994" />
      </geometry>
    </collision>
    <visual name="sdh_f1_proximal_link_end0">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_f1_proximal_link_end0">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
    </collision>
    <visual name="sdh_f1_proximal_link_end1">
      <origin xyz="0 0 0.086499999999999994" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_f1_proximal_link_end1">
      <origin xyz="0 0 0.086499999999999994" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
    </collision>
    <visual name="sdh_f1_proximal_face">
      <origin xyz="0.0076499999999999997 0 0.043499999999999997" rpy="0 0 0" />
      <geometry>
        <box size="0.015299999999999999 0.024 0.047600000000000003" />
      </geometry>
      <material name="rgba 0.15 0.15 0.15 1">
        <color rgba="0.15 0.15 0.15 1" />
      </material>
    </visual>
    <collision name="sdh_f1_proximal_face">
      <origin xyz="0.0076499999999999997 0 0.043499999999999997" rpy="0 0 0" />
      <geometry>
        <box size="0.015299999999999999 0.024 0.047600000000000003" />
      </geometry>
    </collision>
  </link>
  <link name="sdh_f1_distal">
    <graspsim kind="rigid" material="rubber" />
    <inertial>
      <origin xyz="0.0019123337932661676 0 0.030312318304081636" rpy="0 0 0" />
      <mass value="0.092899999999999996" />
      <inertia ixx="4.2235609325879701e-05" ixy="0" ixz="-1.5611827043889685e-06" iyy="4.2496380763813601e-05" iyz="0" izz="8.9724626772783326e-06" />
    </inertial>
    <visual name="sdh_f1_distal_link">
      <origin xyz="0 0 0.02725" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.014" length="0.0545" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_f1_distal_link">
      <origin xyz="0 0 0.02725" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.014" length="0.0545" />
      </geometry>
    </collision>
    <visual name="sdh_f1_distal_link_end0">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_f1_distal_link_end0">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
    </collision>
    <visual name="sdh_f1_distal_link_end1">
      <origin xyz="0 0 0.0545" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_f1_distal_link_end1">
      <origin xyz="0 0 0.0545" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
    </collision>
    <visual name="sdh_f1_distal_face">
      <origin xyz="0.0074000000000000003 0 0.039100000000000003" rpy="0 0 0" />
      <geometry>
        <box size="0.014800000000000001 0.024 0.044200000000000003" />
      </geometry>
      <material name="rgba 0.15 0.15 0.15 1">
        <color rgba="0.15 0.15 0.15 1" />
      </material>
    </visual>
    <collision name="sdh_f1_distal_face">
      <origin xyz="0.0074000000000000003 0 0.039100000000000003" rpy="0 0 0" />
      <geometry>
        <box size="0.014800000000000001 0.024 0.044200000000000003" />
      </geometry>
    </collision>
  </link>
  <link name="sdh_f2_base">
    <graspsim kind="rigid" material="plastic" />
    <inertial>
      <origin xyz="0 0 0.0082500000000000004" rpy="0 0 0" />
      <mass value="0.047" />
      <inertia ixx="5.5342499999999996e-06" ixy="0" ixz="0" iyy="5.5342499999999996e-06" iyz="0" izz="8.9358750000000002e-06" />
    </inertial>
    <visual name="sdh_f2_base_disc">
      <origin xyz="0 0 0.0082500000000000004" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0195" length="0.016500000000000001" />
      </geometry>
      <material name="rgba 0.25 0.25 0.28 1">
        <color rgba="0.25 0.25 0.28 1" />
      </material>
    </visual>
    <collision name="sdh_f2_base_disc">
      <origin xyz="0 0 0.0082500000000000004" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0195" length="0.016500000000000001" />
      </geometry>
    </collision>
  </link>
  <link name="sdh_f2_proximal">
    <graspsim kind="rigid" material="plastic" />
    <inertial>
      <origin xyz="0.0016259705011203028 0 0.043303136290886286" rpy="0 0 0" />
      <mass value="0.16700000000000001" />
      <inertia ixx="0.00013724148037245776" ixy="0" ixz="-5.3455795487924994e-08" iyy="0.00013786588522131252" iyz="0" izz="1.6461919228388195e-05" />
    </inertial>
    <visual name="sdh_f2_proximal_link">
      <origin xyz="0 0 0.043249999999999997" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.014" length="0.086499999999999994" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_f2_proximal_link">
      <origin xyz="0 0 0.043249999999999997" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.014" length="0.086499999999999994" />
      </geometry>
    </collision>
    <visual name="sdh_f2_proximal_link_end0">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_f2_proximal_link_end0">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
    </collision>
    <visual name="sdh_f2_proximal_link_end1">
      <origin xyz="0 0 0.086499999999999994" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_f2_proximal_link_end1">
      <origin xyz="0 0 0.086499999999999994" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
    </collision>
    <visual name="sdh_f2_proximal_face">
      <origin xyz="0.0076499999999999997 0 0.043499999999999997" rpy="0 0 0" />
      <geometry>
        <box size="0.015299999999999999 0.024 0.047600000000000003" />
      </geometry>
      <material name="rgba 0.15 0.15 0.15 1">
        <color rgba="0.15 0.15 0.15 1" />
      </material>
    </visual>
    <collision name="sdh_f2_proximal_face">
      <origin xyz="0.0076499999999999997 0 0.043499999999999997" rpy="0 0 0" />
      <geometry>
        <box size="0.015299999999999999 0.024 0.047600000000000003" />
      </geometry>
    </collision>
  </link>
  <link name="sdh_f2_distal">
    <graspsim kind="rigid" material="rubber" />
    <inertial>
      <origin xyz="0.0019123337932661676 0 0.030312318304081636" rpy="0 0 0" />
      <mass value="0.092899999999999996" />
      <inertia ixx="4.2235609325879701e-05" ixy="0" ixz="-1.5611827043889685e-06" iyy="4.2496380763813601e-05" iyz="0" izz="8.9724626772783326e-06" />
    </inertial>
    <visual name="sdh_f2_distal_link">
      <origin xyz="0 0 0.02725" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.014" length="0.0545" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_f2_distal_link">
      <origin xyz="0 0 0.02725" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.014" length="0.0545" />
      </geometry>
    </collision>
    <visual name="sdh_f2_distal_link_end0">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_f2_distal_link_end0">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
    </collision>
    <visual name="sdh_f2_distal_link_end1">
      <origin xyz="0 0 0.0545" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_f2_distal_link_end1">
      <origin xyz="0 0 0.0545" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
    </collision>
    <visual name="sdh_f2_distal_face">
      <origin xyz="0.0074000000000000003 0 0.039100000000000003" rpy="0 0 0" />
      <geometry>
        <box size="0.014800000000000001 0.024 0.044200000000000003" />
      </geometry>
      <material name="rgba 0.15 0.15 0.15 1">
        <color rgba="0.15 0.15 0.15 1" />
      </material>
    </visual>
    <collision name="sdh_f2_distal_face">
      <origin xyz="0.0074000000000000003 0 0.039100000000000003" rpy="0 0 0" />
      <geometry>
        <box size="0.014800000000000001 0.024 0.044200000000000003" />
      </geometry>
    </collision>
  </link>
  <link name="sdh_thumb_base">
    <graspsim kind="kinematic" material="plastic" />
    <inertial>
      <origin xyz="0 0 0.0082500000000000004" rpy="0 0 0" />
      <mass value="0.047" />
      <inertia ixx="5.5342499999999996e-06" ixy="0" ixz="0" iyy="5.5342499999999996e-06" iyz="0" izz="8.9358750000000002e-06" />
    </inertial>
    <visual name="sdh_thumb_base_disc">
      <origin xyz="0 0 0.0082500000000000004" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0195" length="0.016500000000000001" />
      </geometry>
      <material name="rgba 0.25 0.25 0.28 1">
        <color rgba="0.25 0.25 0.28 1" />
      </material>
    </visual>
    <collision name="sdh_thumb_base_disc">
      <origin xyz="0 0 0.0082500000000000004" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0195" length="0.016500000000000001" />
      </geometry>
    </collision>
  </link>
  <link name="sdh_thumb_proximal">
    <graspsim kind="rigid" material="plastic" />
    <inertial>
      <origin xyz="0.0016259705011203028 0 0.043303136290886286" rpy="0 0 0" />
      <mass value="0.16700000000000001" />
      <inertia ixx="0.00013724148037245776" ixy="0" ixz="-5.3455795487924994e-08" iyy="0.00013786588522131252" iyz="0" izz="1.6461919228388195e-05" />
    </inertial>
    <visual name="sdh_thumb_proximal_link">
      <origin xyz="0 0 0.043249999999999997" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.014" length="0.086499999999999994" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_thumb_proximal_link">
      <origin xyz="0 0 0.043249999999999997" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.014" length="0.086499999999999994" />
      </geometry>
    </collision>
    <visual name="sdh_thumb_proximal_link_end0">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_thumb_proximal_link_end0">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
    </collision>
    <visual name="sdh_thumb_proximal_link_end1">
      <origin xyz="0 0 0.086499999999999994" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_thumb_proximal_link_end1">
      <origin xyz="0 0 0.086499999999999994" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
    </collision>
    <visual name="sdh_thumb_proximal_face">
      <origin xyz="0.0076499999999999997 0 0.043499999999999997" rpy="0 0 0" />
      <geometry>
        <box size="0.015299999999999999 0.024 0.047600000000000003" />
      </geometry>
      <material name="rgba 0.15 0.15 0.15 1">
        <color rgba="0.15 0.15 0.15 1" />
      </material>
    </visual>
    <collision name="sdh_thumb_proximal_face">
      <origin xyz="0.0076499999999999997 0 0.043499999999999997" rpy="0 0 0" />
      <geometry>
        <box size="0.015299999999999999 0.024 0.047600000000000003" />
      </geometry>
    </collision>
  </link>
  <link name="sdh_thumb_distal">
    <graspsim kind="rigid" material="rubber" />
    <inertial>
      <origin xyz="0.0019123337932661676 0 0.030312318304081636" rpy="0 0 0" />
      <mass value="0.092899999999999996" />
      <inertia ixx="4.2235609325879701e-05" ixy="0" ixz="-1.5611827043889685e-06" iyy="4.2496380763813601e-05" iyz="0" izz="8.9724626772783326e-06" />
    </inertial>
    <visual name="sdh_thumb_distal_link">
      <origin xyz="0 0 0.02725" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.014" length="0.0545" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_thumb_distal_link">
      <origin xyz="0 0 0.02725" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.014" length="0.0545" />
      </geometry>
    </collision>
    <visual name="sdh_thumb_distal_link_end0">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_thumb_distal_link_end0">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
    </collision>
    <visual name="sdh_thumb_distal_link_end1">
      <origin xyz="0 0 0.0545" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
      <material name="rgba 0.62 0.62 0.66 1">
        <color rgba="0.62 0.62 0.66 1" />
      </material>
    </visual>
    <collision name="sdh_thumb_distal_link_end1">
      <origin xyz="0 0 0.0545" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.014" />
      </geometry>
    </collision>
    <visual name="sdh_thumb_distal_face">
      <origin xyz="0.0074000000000000003 0 0.039100000000000003" rpy="0 0 0" />
      <geometry>
        <box size="0.014800000000000001 0.024 0.044200000000000003" />
      </geometry>
      <material name="rgba 0.15 0.15 0.15 1">
        <color rgba="0.15 0.15 0.15 1" />
      </material>
    </visual>
    <collision name="sdh_thumb_distal_face">
      <origin xyz="0.0074000000000000003 0 0.039100000000000003" rpy="0 0 0" />
      <geometry>
        <box size="0.014800000000000001 0.024 0.044200000000000003" />
      </geometry>
    </collision>
  </link>
  <joint name="sdh_knuckle" type="revolute">
    <origin xyz="0.019050000000000001 0.033000000000000002 0.074499999999999997" rpy="0 0 3.1415926535897931" />
    <parent link="sdh_palm" />
    <child link="sdh_f1_base" />
    <axis xyz="0 0 1" />
    <limit lower="0" upper="1.5708" effort="2.1000000000000001" velocity="1.3959999999999999" />
    <graspsim acceleration="87.269999999999996" />
  </joint>
  <joint name="sdh_f1_proximal_joint" type="revolute">
    <origin xyz="0 0 0.016500000000000001" rpy="0 0 0" />
    <parent link="sdh_f1_base" />
    <child link="sdh_f1_proximal" />
    <axis xyz="0 1 0" />
    <limit lower="-1.5708" upper="1.5708" effort="2.1000000000000001" velocity="1.7450000000000001" />
    <graspsim acceleration="6.9809999999999999" />
  </joint>
  <joint name="sdh_f1_distal_joint" type="revolute">
    <origin xyz="0 0 0.086499999999999994" rpy="0 0 0" />
    <parent link="sdh_f1_proximal" />
    <child link="sdh_f1_distal" />
    <axis xyz="0 1 0" />
    <limit lower="-1.5708" upper="1.5708" effort="1.3999999999999999" velocity="1.7450000000000001" />
    <graspsim acceleration="26.18" />
  </joint>
  <joint name="sdh_knuckle_mirror" type="revolute">
    <origin xyz="0.019050000000000001 -0.033000000000000002 0.074499999999999997" rpy="0 0 3.1415926535897931" />
    <parent link="sdh_palm" />
    <child link="sdh_f2_base" />
    <axis xyz="0 0 -1" />
    <limit lower="0" upper="1.5708" effort="2.1000000000000001" velocity="1.3959999999999999" />
    <mimic joint="sdh_knuckle" multiplier="1" offset="0" />
    <graspsim acceleration="87.269999999999996" />
  </joint>
  <joint name="sdh_f2_proximal_joint" type="revolute">
    <origin xyz="0 0 0.016500000000000001" rpy="0 0 0" />
    <parent link="sdh_f2_base" />
    <child link="sdh_f2_proximal" />
    <axis xyz="0 1 0" />
    <limit lower="-1.5708" upper="1.5708" effort="2.1000000000000001" velocity="1.7450000000000001" />
    <graspsim acceleration="6.9809999999999999" />
  </joint>
  <joint name="sdh_f2_distal_joint" type="revolute">
    <origin xyz="0 0 0.086499999999999994" rpy="0 0 0" />
    <parent link="sdh_f2_proximal" />
    <child link="sdh_f2_distal" />
    <axis xyz="0 1 0" />
    <limit lower="-1.5708" upper="1.5708" effort="1.3999999999999999" velocity="1.7450000000000001" />
    <graspsim acceleration="26.18" />
  </joint>
  <joint name="sdh_thumb_base_weld" type="fixed">
    <origin xyz="-0.038109999999999998 0 0.074499999999999997" rpy="0 0 0" />
    <parent link="sdh_palm" />
    <child link="sdh_thumb_base" />
  </joint>
  <joint name="sdh_thumb_proximal_joint" type="revolute">
    <origin xyz="0 0 0.016500000000000001" rpy="0 0 0" />
    <parent link="sdh_thumb_base" />
    <child link="sdh_thumb_proximal" />
    <axis xyz="0 1 0" />
    <limit lower="-1.5708" upper="1.5708" effort="2.1000000000000001" velocity="1.7450000000000001" />
    <graspsim acceleration="6.9809999999999999" />
  </joint>
  <joint name="sdh_thumb_distal_joint" type="revolute">
    <origin xyz="0 0 0.086499999999999994" rpy="0 0 0" />
    <parent link="sdh_thumb_proximal" />
    <child link="sdh_thumb_distal" />
    <axis xyz="0 1 0" />
    <limit lower="-1.5708" upper="1.5708" effort="1.3999999999999999" velocity="1.7450000000000001" />
    <graspsim acceleration="26.18" />
  </joint>
  <link name="sdh_f1_tip" />
  <joint name="sdh_f1_tip_weld" type="fixed">
    <origin xyz="0 0 0.068500000000000005" rpy="0 0 0" />
    <parent link="sdh_f1_distal" />
    <child link="sdh_f1_tip" />
  </joint>
  <link name="sdh_f2_tip" />
  <joint name="sdh_f2_tip_weld" type="fixed">
    <origin xyz="0 0 0.068500000000000005" rpy="0 0 0" />
    <parent link="sdh_f2_distal" />
    <child link="sdh_f2_tip" />
  </joint>
  <link name="sdh_thumb_tip" />
  <joint name="sdh_thumb_tip_weld" type="fixed">
    <origin xyz="0 0 0.068500000000000005" rpy="0 0 0" />
    <parent link="sdh_thumb_distal" />
    <child link="sdh_thumb_tip" />
  </joint>
  <link name="sdh_center" />
  <joint name="sdh_center_weld" type="fixed">
    <origin xyz="0 0 0.090999999999999998" rpy="0 0 0" />
    <parent link="sdh_palm" />
    <child link="sdh_center" />
  </joint>
  <link name="sdh_grasp" />
  <joint name="sdh_grasp_weld" type="fixed">
    <origin xyz="0 0 0.14999999999999999" rpy="0 0 0" />
    <parent link="sdh_palm" />
    <child link="sdh_grasp" />
  </joint>
</robot>
