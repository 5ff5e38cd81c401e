<?xml version="1.0"?>
<!-- ergolift payload: a 4 kg box (0.40 x 0.30 x 0.20 m along x, y, z) with four handle blocks
     (0.10 x 0.025 x 0.03 m, 0.05 kg each) on its lateral faces, all in one rigid link "box"
     (uniform-density boxes; composite inertia about the centre of mass). Total mass 4 kg.
     Box frame: origin at the centre of the box, x from the robot side toward the human side,
     z up. Handle frames at the grasp points (centre of the outer face of a handle block, where
     the palm centre sits): z into the box (grasp normal), y up (box +z), x = y cross z. -->
<robot name="box_4kg">
  <material name="grey"><color rgba="0.6 0.6 0.62 1"/></material>
  <material name="dark"><color rgba="0.25 0.25 0.28 1"/></material>
  <material name="orange"><color rgba="0.9 0.5 0.1 1"/></material>
  <material name="brown"><color rgba="0.65 0.45 0.25 1"/></material>
  <link name="box">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.0464733333" ixy="0" ixz="0" iyy="0.066395" iyz="0" izz="0.087505"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.4 0.3 0.2"/></geometry>
      <material name="brown"/>
    </visual>
    <visual>
      <origin xyz="-0.12 -0.1625 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.025 0.03"/></geometry>
      <material name="brown"/>
    </visual>
    <visual>
      <origin xyz="-0.12 0.1625 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.025 0.03"/></geometry>
      <material name="brown"/>
    </visual>
    <visual>
      <origin xyz="0.12 -0.1625 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.025 0.03"/></geometry>
      <material name="brown"/>
    </visual>
    <visual>
      <origin xyz="0.12 0.1625 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.025 0.03"/></geometry>
      <material name="brown"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.4 0.3 0.2"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.12 -0.1625 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.025 0.03"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.12 0.1625 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.025 0.03"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.12 -0.1625 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.025 0.03"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.12 0.1625 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.025 0.03"/></geometry>
    </collision>
  </link>
  <link name="robot_left_handle"/>
  <link name="robot_right_handle"/>
  <link name="human_left_handle"/>
  <link name="human_right_handle"/>
  <joint name="robot_left_handle_fixed_joint" type="fixed">
    <origin xyz="-0.12 0.175 0" rpy="1.5707963267948966 0 0"/>
    <parent link="box"/>
    <child link="robot_left_handle"/>
  </joint>
  <joint name="robot_right_handle_fixed_joint" type="fixed">
    <origin xyz="-0.12 -0.175 0" rpy="1.5707963267948966 0 3.1415926535897931"/>
    <parent link="box"/>
    <child link="robot_right_handle"/>
  </joint>
  <joint name="human_left_handle_fixed_joint" type="fixed">
    <origin xyz="0.12 -0.175 0" rpy="1.5707963267948966 0 3.1415926535897931"/>
    <parent link="box"/>
    <child link="human_left_handle"/>
  </joint>
  <joint name="human_right_handle_fixed_joint" type="fixed">
    <origin xyz="0.12 0.175 0" rpy="1.5707963267948966 0 0"/>
    <parent link="box"/>
    <child link="human_right_handle"/>
  </joint>
</robot>
