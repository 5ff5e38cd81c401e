<?xml version="1.0"?>
<!-- ergolift humanoid: a robot of iCub 3's size and joint layout, built from boxes, cylinders and
     spheres of uniform density. Inertias are those of the shapes (about the centre of mass,
     inertial frame parallel to the link frame). 32 revolute joints; total mass 52.150 kg;
     height 1.250 m (sole to top of head). At zero joint positions: upright, x forward, z up,
     y left, arms hanging; all link frames parallel to root_link (pelvis). Frames: l_sole/r_sole
     at the centre of the bottom face of the foot box (z up, x forward), l_hand/r_hand at the
     centre of the palm face of the hand box (parallel to root_link at zero). Masses: each leg
     13.4 kg, each arm 4.2 kg, pelvis 3.6 kg, torso joints 1.7 kg, chest with battery 8.6 kg,
     neck 0.55 kg, head 2.5 kg. Joint ranges after iCub's; velocity and effort limits are those
     of the drives of a robot of this size. SI units, radians. -->
<robot name="ergolift_humanoid">
  <material name="grey"><color rgba="0.6 0.6 0.62 1"/></material>
  <material name="dark"><color rgba="0.25 0.25 0.28 1"/></material>
  <material name="orange"><color rgba="0.9 0.5 0.1 1"/></material>
  <material name="brown"><color rgba="0.65 0.45 0.25 1"/></material>
  <link name="root_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3.6"/>
      <inertia ixx="0.01443" ixy="0" ixz="0" iyy="0.00675" iyz="0" izz="0.01632"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.12 0.2 0.09"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.12 0.2 0.09"/></geometry>
    </collision>
  </link>
  <link name="torso_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.0006825" ixy="0" ixz="0" iyy="0.000405" iyz="0" izz="0.0006825"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.08"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="torso_2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00036" ixy="0" ixz="0" iyy="0.000606666667" iyz="0" izz="0.000606666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.08"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="chest">
    <inertial>
      <origin xyz="-0.01 0 0.105" rpy="0 0 0"/>
      <mass value="8.6"/>
      <inertia ixx="0.072885" ixy="0" ixz="0" iyy="0.0499516667" iyz="0" izz="0.0596266667"/>
    </inertial>
    <visual>
      <origin xyz="-0.01 0 0.105" rpy="0 0 0"/>
      <geometry><box size="0.16 0.24 0.21"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.01 0 0.105" rpy="0 0 0"/>
      <geometry><box size="0.16 0.24 0.21"/></geometry>
    </collision>
  </link>
  <link name="neck_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="7e-05" ixy="0" ixz="0" iyy="6e-05" iyz="0" izz="7e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="neck_2">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="5.83333333e-05" ixy="0" ixz="0" iyy="5.83333333e-05" iyz="0" izz="5e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="head">
    <inertial>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.009025" ixy="0" ixz="0" iyy="0.009025" iyz="0" izz="0.009025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <geometry><sphere radius="0.095"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <geometry><sphere radius="0.095"/></geometry>
    </collision>
  </link>
  <link name="l_shoulder_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.000215" ixy="0" ixz="0" iyy="0.00027" iyz="0" izz="0.000215"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.04"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="l_shoulder_2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000225" ixy="0" ixz="0" iyy="0.0002625" iyz="0" izz="0.0002625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.06"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="l_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00228" ixy="0" ixz="0" iyy="0.00228" iyz="0" izz="0.00072"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.12"/></geometry>
    </collision>
  </link>
  <link name="l_elbow_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="9.11458333e-05" ixy="0" ixz="0" iyy="7.8125e-05" iyz="0" izz="9.11458333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.05"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.05"/></geometry>
    </collision>
  </link>
  <link name="l_forearm">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.000890625" ixy="0" ixz="0" iyy="0.000890625" iyz="0" izz="0.00028125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="l_wrist_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="4.5e-06" ixy="0" ixz="0" iyy="4.5e-06" iyz="0" izz="4.5e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.015"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.015"/></geometry>
    </collision>
  </link>
  <link name="l_hand_palm">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000225" ixy="0" ixz="0" iyy="0.000325" iyz="0" izz="0.000145"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.07 0.03 0.09"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.07 0.03 0.09"/></geometry>
    </collision>
  </link>
  <link name="l_hand"/>
  <link name="r_shoulder_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.000215" ixy="0" ixz="0" iyy="0.00027" iyz="0" izz="0.000215"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.04"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="r_shoulder_2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000225" ixy="0" ixz="0" iyy="0.0002625" iyz="0" izz="0.0002625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.06"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="r_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00228" ixy="0" ixz="0" iyy="0.00228" iyz="0" izz="0.00072"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.12"/></geometry>
    </collision>
  </link>
  <link name="r_elbow_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="9.11458333e-05" ixy="0" ixz="0" iyy="7.8125e-05" iyz="0" izz="9.11458333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.05"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.05"/></geometry>
    </collision>
  </link>
  <link name="r_forearm">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.000890625" ixy="0" ixz="0" iyy="0.000890625" iyz="0" izz="0.00028125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="r_wrist_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="4.5e-06" ixy="0" ixz="0" iyy="4.5e-06" iyz="0" izz="4.5e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.015"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.015"/></geometry>
    </collision>
  </link>
  <link name="r_hand_palm">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000225" ixy="0" ixz="0" iyy="0.000325" iyz="0" izz="0.000145"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.07 0.03 0.09"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.07 0.03 0.09"/></geometry>
    </collision>
  </link>
  <link name="r_hand"/>
  <link name="l_hip_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.0009975" ixy="0" ixz="0" iyy="0.000855" iyz="0" izz="0.0009975"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.06"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="l_hip_2">
    <inertial>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0009" ixy="0" ixz="0" iyy="0.00151666667" iyz="0" izz="0.00151666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.035" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.08"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.035" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="l_upper_leg">
    <inertial>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <mass value="3.4"/>
      <inertia ixx="0.00990958333" ixy="0" ixz="0" iyy="0.00990958333" iyz="0" izz="0.0034425"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.17"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.17"/></geometry>
    </collision>
  </link>
  <link name="l_lower_leg">
    <inertial>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <mass value="4.3"/>
      <inertia ixx="0.013786875" ixy="0" ixz="0" iyy="0.013786875" iyz="0" izz="0.00435375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.18"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.18"/></geometry>
    </collision>
  </link>
  <link name="l_ankle_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000131733333" ixy="0" ixz="0" iyy="9.68e-05" iyz="0" izz="0.000131733333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.022" length="0.05"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.022" length="0.05"/></geometry>
    </collision>
  </link>
  <link name="l_foot">
    <inertial>
      <origin xyz="0.03 0 -0.04" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.00159833333" ixy="0" ixz="0" iyy="0.00747833333" iyz="0" izz="0.00870333333"/>
    </inertial>
    <visual>
      <origin xyz="0.03 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.25 0.11 0.04"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.03 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.25 0.11 0.04"/></geometry>
    </collision>
  </link>
  <link name="l_sole"/>
  <link name="r_hip_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.0009975" ixy="0" ixz="0" iyy="0.000855" iyz="0" izz="0.0009975"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.06"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="r_hip_2">
    <inertial>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0009" ixy="0" ixz="0" iyy="0.00151666667" iyz="0" izz="0.00151666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.035" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.08"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.035" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="r_upper_leg">
    <inertial>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <mass value="3.4"/>
      <inertia ixx="0.00990958333" ixy="0" ixz="0" iyy="0.00990958333" iyz="0" izz="0.0034425"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.17"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.17"/></geometry>
    </collision>
  </link>
  <link name="r_lower_leg">
    <inertial>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <mass value="4.3"/>
      <inertia ixx="0.013786875" ixy="0" ixz="0" iyy="0.013786875" iyz="0" izz="0.00435375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.18"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.18"/></geometry>
    </collision>
  </link>
  <link name="r_ankle_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000131733333" ixy="0" ixz="0" iyy="9.68e-05" iyz="0" izz="0.000131733333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.022" length="0.05"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.022" length="0.05"/></geometry>
    </collision>
  </link>
  <link name="r_foot">
    <inertial>
      <origin xyz="0.03 0 -0.04" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.00159833333" ixy="0" ixz="0" iyy="0.00747833333" iyz="0" izz="0.00870333333"/>
    </inertial>
    <visual>
      <origin xyz="0.03 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.25 0.11 0.04"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.03 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.25 0.11 0.04"/></geometry>
    </collision>
  </link>
  <link name="r_sole"/>
  <joint name="torso_pitch" type="revolute">
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <parent link="root_link"/>
    <child link="torso_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.314159265" upper="0.785398163" velocity="3.5" effort="60"/>
  </joint>
  <joint name="torso_roll" type="revolute">
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <parent link="torso_1"/>
    <child link="torso_2"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.401425728" upper="0.401425728" velocity="3.5" effort="60"/>
  </joint>
  <joint name="torso_yaw" type="revolute">
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <parent link="torso_2"/>
    <child link="chest"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.750491578" upper="0.750491578" velocity="3.5" effort="40"/>
  </joint>
  <joint name="neck_pitch" type="revolute">
    <origin xyz="0 0 0.225" rpy="0 0 0"/>
    <parent link="chest"/>
    <child link="neck_1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.523598776" upper="0.383972435" velocity="5" effort="10"/>
  </joint>
  <joint name="neck_roll" type="revolute">
    <origin xyz="0 0 0.015" rpy="0 0 0"/>
    <parent link="neck_1"/>
    <child link="neck_2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.34906585" upper="0.34906585" velocity="5" effort="10"/>
  </joint>
  <joint name="neck_yaw" type="revolute">
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <parent link="neck_2"/>
    <child link="head"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398163" upper="0.785398163" velocity="5" effort="10"/>
  </joint>
  <joint name="l_shoulder_pitch" type="revolute">
    <origin xyz="0 0.145 0.17" rpy="0 0 0"/>
    <parent link="chest"/>
    <child link="l_shoulder_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.96705973" upper="0.34906585" velocity="5" effort="40"/>
  </joint>
  <joint name="l_shoulder_roll" type="revolute">
    <origin xyz="0 0.03 0" rpy="0 0 0"/>
    <parent link="l_shoulder_1"/>
    <child link="l_shoulder_2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.0523598776" upper="2.7925268" velocity="5" effort="40"/>
  </joint>
  <joint name="l_shoulder_yaw" type="revolute">
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <parent link="l_shoulder_2"/>
    <child link="l_upper_arm"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.872664626" upper="1.3962634" velocity="5" effort="20"/>
  </joint>
  <joint name="l_elbow" type="revolute">
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
    <parent link="l_upper_arm"/>
    <child link="l_elbow_1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.0523598776" upper="1.85004901" velocity="5" effort="20"/>
  </joint>
  <joint name="l_wrist_prosup" type="revolute">
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <parent link="l_elbow_1"/>
    <child link="l_forearm"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.3962634" upper="1.3962634" velocity="8" effort="3"/>
  </joint>
  <joint name="l_wrist_pitch" type="revolute">
    <origin xyz="0 0 -0.12" rpy="0 0 0"/>
    <parent link="l_forearm"/>
    <child link="l_wrist_1"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1.22173048" upper="0.436332313" velocity="8" effort="3"/>
  </joint>
  <joint name="l_wrist_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_wrist_1"/>
    <child link="l_hand_palm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.261799388" upper="0.610865238" velocity="8" effort="3"/>
  </joint>
  <joint name="l_hand_fixed_joint" type="fixed">
    <origin xyz="0 -0.015 -0.06" rpy="0 0 0"/>
    <parent link="l_hand_palm"/>
    <child link="l_hand"/>
  </joint>
  <joint name="r_shoulder_pitch" type="revolute">
    <origin xyz="0 -0.145 0.17" rpy="0 0 0"/>
    <parent link="chest"/>
    <child link="r_shoulder_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.96705973" upper="0.34906585" velocity="5" effort="40"/>
  </joint>
  <joint name="r_shoulder_roll" type="revolute">
    <origin xyz="0 -0.03 0" rpy="0 0 0"/>
    <parent link="r_shoulder_1"/>
    <child link="r_shoulder_2"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.0523598776" upper="2.7925268" velocity="5" effort="40"/>
  </joint>
  <joint name="r_shoulder_yaw" type="revolute">
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <parent link="r_shoulder_2"/>
    <child link="r_upper_arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.872664626" upper="1.3962634" velocity="5" effort="20"/>
  </joint>
  <joint name="r_elbow" type="revolute">
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
    <parent link="r_upper_arm"/>
    <child link="r_elbow_1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.0523598776" upper="1.85004901" velocity="5" effort="20"/>
  </joint>
  <joint name="r_wrist_prosup" type="revolute">
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <parent link="r_elbow_1"/>
    <child link="r_forearm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3962634" upper="1.3962634" velocity="8" effort="3"/>
  </joint>
  <joint name="r_wrist_pitch" type="revolute">
    <origin xyz="0 0 -0.12" rpy="0 0 0"/>
    <parent link="r_forearm"/>
    <child link="r_wrist_1"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.22173048" upper="0.436332313" velocity="8" effort="3"/>
  </joint>
  <joint name="r_wrist_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_wrist_1"/>
    <child link="r_hand_palm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.261799388" upper="0.610865238" velocity="8" effort="3"/>
  </joint>
  <joint name="r_hand_fixed_joint" type="fixed">
    <origin xyz="0 0.015 -0.06" rpy="0 0 0"/>
    <parent link="r_hand_palm"/>
    <child link="r_hand"/>
  </joint>
  <joint name="l_hip_pitch" type="revolute">
    <origin xyz="0 0.07 -0.07" rpy="0 0 0"/>
    <parent link="root_link"/>
    <child link="l_hip_1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.785398163" upper="2.00712864" velocity="3.5" effort="80"/>
  </joint>
  <joint name="l_hip_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_hip_1"/>
    <child link="l_hip_2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.174532925" upper="1.95476876" velocity="3.5" effort="80"/>
  </joint>
  <joint name="l_hip_yaw" type="revolute">
    <origin xyz="0 0 -0.07" rpy="0 0 0"/>
    <parent link="l_hip_2"/>
    <child link="l_upper_leg"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3962634" upper="1.3962634" velocity="3.5" effort="40"/>
  </joint>
  <joint name="l_knee" type="revolute">
    <origin xyz="0 0 -0.21" rpy="0 0 0"/>
    <parent link="l_upper_leg"/>
    <child link="l_lower_leg"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.00712864" upper="0.0872664626" velocity="3.5" effort="80"/>
  </joint>
  <joint name="l_ankle_pitch" type="revolute">
    <origin xyz="0 0 -0.22" rpy="0 0 0"/>
    <parent link="l_lower_leg"/>
    <child link="l_ankle_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.785398163" upper="0.785398163" velocity="3.5" effort="60"/>
  </joint>
  <joint name="l_ankle_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_ankle_1"/>
    <child link="l_foot"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.436332313" upper="0.436332313" velocity="3.5" effort="30"/>
  </joint>
  <joint name="l_sole_fixed_joint" type="fixed">
    <origin xyz="0.03 0 -0.06" rpy="0 0 0"/>
    <parent link="l_foot"/>
    <child link="l_sole"/>
  </joint>
  <joint name="r_hip_pitch" type="revolute">
    <origin xyz="0 -0.07 -0.07" rpy="0 0 0"/>
    <parent link="root_link"/>
    <child link="r_hip_1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.785398163" upper="2.00712864" velocity="3.5" effort="80"/>
  </joint>
  <joint name="r_hip_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_hip_1"/>
    <child link="r_hip_2"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.174532925" upper="1.95476876" velocity="3.5" effort="80"/>
  </joint>
  <joint name="r_hip_yaw" type="revolute">
    <origin xyz="0 0 -0.07" rpy="0 0 0"/>
    <parent link="r_hip_2"/>
    <child link="r_upper_leg"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.3962634" upper="1.3962634" velocity="3.5" effort="40"/>
  </joint>
  <joint name="r_knee" type="revolute">
    <origin xyz="0 0 -0.21" rpy="0 0 0"/>
    <parent link="r_upper_leg"/>
    <child link="r_lower_leg"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.00712864" upper="0.0872664626" velocity="3.5" effort="80"/>
  </joint>
  <joint name="r_ankle_pitch" type="revolute">
    <origin xyz="0 0 -0.22" rpy="0 0 0"/>
    <parent link="r_lower_leg"/>
    <child link="r_ankle_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.785398163" upper="0.785398163" velocity="3.5" effort="60"/>
  </joint>
  <joint name="r_ankle_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_ankle_1"/>
    <child link="r_foot"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.436332313" upper="0.436332313" velocity="3.5" effort="30"/>
  </joint>
  <joint name="r_sole_fixed_joint" type="fixed">
    <origin xyz="0.03 0 -0.06" rpy="0 0 0"/>
    <parent link="r_foot"/>
    <child link="r_sole"/>
  </joint>
</robot>
