<?xml version="1.0"?>
<!-- Human model written by ergolift-human for height 1.8 m, mass 75.4 kg, sex male.
     29 revolute joints; segments of boxes, cylinders and a sphere; total mass 75.400000 kg; height 1.8 m (sole to vertex).
     Segment masses, lengths, centres of mass and radii of gyration: P. de Leva,
     "Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters",
     J. Biomech. 29(9):1223-1230, 1996 (Table 4, male subjects), scaled to the stature.
     Joint ranges: AAOS, "Joint Motion: Method of Measuring and Recording", 1965.
     Zero joint positions: upright, x forward, z up, y left, arms hanging, palms
     facing the thighs. SI units, radians. -->
<robot name="human">
  <material name="skin"><color rgba="0.85 0.68 0.55 1"/></material>
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0.0585333516" rpy="0 0 0"/>
      <mass value="8.422180"/>
      <inertia ixx="0.0723101876" ixy="0" ixz="0" iyy="0.0580433479" iyz="0" izz="0.0658757328"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0753324988" rpy="0 0 0"/>
      <geometry><box size="0.190617493 0.293257681 0.150664998"/></geometry>
      <material name="skin"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0753324988" rpy="0 0 0"/>
      <geometry><box size="0.190617493 0.293257681 0.150664998"/></geometry>
    </collision>
  </link>
  <link name="lumbar_f1"/>
  <link name="lumbar_f2"/>
  <link name="middle_trunk">
    <inertial>
      <origin xyz="0 0 0.12251939" rpy="0 0 0"/>
      <mass value="12.312820"/>
      <inertia ixx="0.142053452" ixy="0" ixz="0" iyy="0.0896923209" iyz="0" izz="0.133921227"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.111421781" rpy="0 0 0"/>
      <geometry><box size="0.189511425 0.291556039 0.222843562"/></geometry>
      <material name="skin"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.111421781" rpy="0 0 0"/>
      <geometry><box size="0.189511425 0.291556039 0.222843562"/></geometry>
    </collision>
  </link>
  <link name="upper_trunk">
    <inertial>
      <origin xyz="0 0 0.123579495" rpy="0 0 0"/>
      <mass value="12.033840"/>
      <inertia ixx="0.192221939" ixy="0" ixz="0" iyy="0.0772838262" iyz="0" izz="0.162834993"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0882584595" rpy="0 0 0"/>
      <geometry><box size="0.210506556 0.32385624 0.176516919"/></geometry>
      <material name="skin"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0882584595" rpy="0 0 0"/>
      <geometry><box size="0.210506556 0.32385624 0.176516919"/></geometry>
    </collision>
  </link>
  <link name="head">
    <inertial>
      <origin xyz="0 0 0.125538398" rpy="0 0 0"/>
      <mass value="5.232760"/>
      <inertia ixx="0.030309358" ixy="0" ixz="0" iyy="0.0327576387" iyz="0" izz="0.0224891217"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.146063356" rpy="0 0 0"/>
      <geometry><sphere radius="0.105113912"/></geometry>
      <material name="skin"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.0120100271" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0420455649" length="0.110435789"/></geometry>
      <material name="skin"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.146063356" rpy="0 0 0"/>
      <geometry><sphere radius="0.105113912"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.0120100271" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0420455649" length="0.110435789"/></geometry>
    </collision>
  </link>
  <link name="pelvis_imu"/>
  <link name="middle_trunk_imu"/>
  <link name="upper_trunk_imu"/>
  <link name="head_imu"/>
  <link name="l_shoulder_f1"/>
  <link name="l_shoulder_f2"/>
  <link name="l_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.168138042" rpy="0 0 0"/>
      <mass value="2.043340"/>
      <inertia ixx="0.0140834704" ixy="0" ixz="0" iyy="0.0125465559" iyz="0" izz="0.00432846728"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.145649725" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0472525826" length="0.29129945"/></geometry>
      <material name="skin"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.145649725" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0472525826" length="0.29129945"/></geometry>
    </collision>
  </link>
  <link name="l_elbow_f1"/>
  <link name="l_forearm">
    <inertial>
      <origin xyz="0 0 -0.127186138" rpy="0 0 0"/>
      <mass value="1.221480"/>
      <inertia ixx="0.00663231809" ixy="0" ixz="0" iyy="0.00719435333" iyz="0" izz="0.00138275214"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.139031633" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0373935273" length="0.278063266"/></geometry>
      <material name="skin"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.139031633" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0373935273" length="0.278063266"/></geometry>
    </collision>
  </link>
  <link name="l_hand_segment">
    <inertial>
      <origin xyz="0 0 -0.0704185656" rpy="0 0 0"/>
      <mass value="0.459940"/>
      <inertia ixx="0.000961736452" ixy="0" ixz="0" iyy="0.00144125436" iyz="0" izz="0.000587638298"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0891374248" rpy="0 0 0"/>
      <geometry><box size="0.0846805536 0.0304668401 0.17827485"/></geometry>
      <material name="skin"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0891374248" rpy="0 0 0"/>
      <geometry><box size="0.0846805536 0.0304668401 0.17827485"/></geometry>
    </collision>
  </link>
  <link name="l_hand"/>
  <link name="l_upper_arm_imu"/>
  <link name="l_forearm_imu"/>
  <link name="l_hand_imu"/>
  <link name="r_shoulder_f1"/>
  <link name="r_shoulder_f2"/>
  <link name="r_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.168138042" rpy="0 0 0"/>
      <mass value="2.043340"/>
      <inertia ixx="0.0140834704" ixy="0" ixz="0" iyy="0.0125465559" iyz="0" izz="0.00432846728"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.145649725" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0472525826" length="0.29129945"/></geometry>
      <material name="skin"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.145649725" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0472525826" length="0.29129945"/></geometry>
    </collision>
  </link>
  <link name="r_elbow_f1"/>
  <link name="r_forearm">
    <inertial>
      <origin xyz="0 0 -0.127186138" rpy="0 0 0"/>
      <mass value="1.221480"/>
      <inertia ixx="0.00663231809" ixy="0" ixz="0" iyy="0.00719435333" iyz="0" izz="0.00138275214"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.139031633" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0373935273" length="0.278063266"/></geometry>
      <material name="skin"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.139031633" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0373935273" length="0.278063266"/></geometry>
    </collision>
  </link>
  <link name="r_hand_segment">
    <inertial>
      <origin xyz="0 0 -0.0704185656" rpy="0 0 0"/>
      <mass value="0.459940"/>
      <inertia ixx="0.000961736452" ixy="0" ixz="0" iyy="0.00144125436" iyz="0" izz="0.000587638298"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0891374248" rpy="0 0 0"/>
      <geometry><box size="0.0846805536 0.0304668401 0.17827485"/></geometry>
      <material name="skin"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0891374248" rpy="0 0 0"/>
      <geometry><box size="0.0846805536 0.0304668401 0.17827485"/></geometry>
    </collision>
  </link>
  <link name="r_hand"/>
  <link name="r_upper_arm_imu"/>
  <link name="r_forearm_imu"/>
  <link name="r_hand_imu"/>
  <link name="l_hip_f1"/>
  <link name="l_hip_f2"/>
  <link name="l_thigh">
    <inertial>
      <origin xyz="0 0 -0.178782478" rpy="0 0 0"/>
      <mass value="10.676640"/>
      <inertia ixx="0.220276662" ixy="0" ixz="0" iyy="0.220276662" iyz="0" izz="0.0451803123"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.218293624" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0855155706" length="0.436587248"/></geometry>
      <material name="skin"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.218293624" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0855155706" length="0.436587248"/></geometry>
    </collision>
  </link>
  <link name="l_shank">
    <inertial>
      <origin xyz="0 0 -0.200115173" rpy="0 0 0"/>
      <mass value="3.264820"/>
      <inertia ixx="0.0427587201" ixy="0" ixz="0" iyy="0.0407702176" iyz="0" izz="0.00697619779"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.224394677" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0481208634" length="0.448789355"/></geometry>
      <material name="skin"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.224394677" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0481208634" length="0.448789355"/></geometry>
    </collision>
  </link>
  <link name="l_ankle_f1"/>
  <link name="l_foot">
    <inertial>
      <origin xyz="0.0591172948 0 -0.0351063921" rpy="0 0 0"/>
      <mass value="1.032980"/>
      <inertia ixx="0.00113140196" ixy="0" ixz="0" iyy="0.00441677957" iyz="0" izz="0.00486003955"/>
    </inertial>
    <visual>
      <origin xyz="0.0747306661 0 -0.0351063921" rpy="0 0 0"/>
      <geometry><box size="0.296895236 0.13142019 0.0702127843"/></geometry>
      <material name="skin"/>
    </visual>
    <collision>
      <origin xyz="0.0747306661 0 -0.0351063921" rpy="0 0 0"/>
      <geometry><box size="0.296895236 0.13142019 0.0702127843"/></geometry>
    </collision>
  </link>
  <link name="l_sole"/>
  <link name="l_shoe_front_ft"/>
  <link name="l_shoe_rear_ft"/>
  <link name="l_thigh_imu"/>
  <link name="l_shank_imu"/>
  <link name="l_foot_imu"/>
  <link name="r_hip_f1"/>
  <link name="r_hip_f2"/>
  <link name="r_thigh">
    <inertial>
      <origin xyz="0 0 -0.178782478" rpy="0 0 0"/>
      <mass value="10.676640"/>
      <inertia ixx="0.220276662" ixy="0" ixz="0" iyy="0.220276662" iyz="0" izz="0.0451803123"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.218293624" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0855155706" length="0.436587248"/></geometry>
      <material name="skin"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.218293624" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0855155706" length="0.436587248"/></geometry>
    </collision>
  </link>
  <link name="r_shank">
    <inertial>
      <origin xyz="0 0 -0.200115173" rpy="0 0 0"/>
      <mass value="3.264820"/>
      <inertia ixx="0.0427587201" ixy="0" ixz="0" iyy="0.0407702176" iyz="0" izz="0.00697619779"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.224394677" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0481208634" length="0.448789355"/></geometry>
      <material name="skin"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.224394677" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0481208634" length="0.448789355"/></geometry>
    </collision>
  </link>
  <link name="r_ankle_f1"/>
  <link name="r_foot">
    <inertial>
      <origin xyz="0.0591172948 0 -0.0351063921" rpy="0 0 0"/>
      <mass value="1.032980"/>
      <inertia ixx="0.00113140196" ixy="0" ixz="0" iyy="0.00441677957" iyz="0" izz="0.00486003955"/>
    </inertial>
    <visual>
      <origin xyz="0.0747306661 0 -0.0351063921" rpy="0 0 0"/>
      <geometry><box size="0.296895236 0.13142019 0.0702127843"/></geometry>
      <material name="skin"/>
    </visual>
    <collision>
      <origin xyz="0.0747306661 0 -0.0351063921" rpy="0 0 0"/>
      <geometry><box size="0.296895236 0.13142019 0.0702127843"/></geometry>
    </collision>
  </link>
  <link name="r_sole"/>
  <link name="r_shoe_front_ft"/>
  <link name="r_shoe_rear_ft"/>
  <link name="r_thigh_imu"/>
  <link name="r_shank_imu"/>
  <link name="r_foot_imu"/>
  <joint name="lumbar_roll" type="revolute">
    <origin xyz="0 0 0.150664998" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="lumbar_f1"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.436332313" upper="0.436332313" velocity="5" effort="150"/>
  </joint>
  <joint name="lumbar_pitch" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="lumbar_f1"/>
    <child link="lumbar_f2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.436332313" upper="1.04719755" velocity="5" effort="200"/>
  </joint>
  <joint name="lumbar_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="lumbar_f2"/>
    <child link="middle_trunk"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523598776" upper="0.523598776" velocity="5" effort="80"/>
  </joint>
  <joint name="thorax_pitch" type="revolute">
    <origin xyz="0 0 0.222843562" rpy="0 0 0"/>
    <parent link="middle_trunk"/>
    <child link="upper_trunk"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.261799388" upper="0.436332313" velocity="5" effort="150"/>
  </joint>
  <joint name="neck_pitch" type="revolute">
    <origin xyz="0 0 0.219724786" rpy="0 0 0"/>
    <parent link="upper_trunk"/>
    <child link="head"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.785398163" upper="0.785398163" velocity="5" effort="40"/>
  </joint>
  <joint name="pelvis_imu_fixed_joint" type="fixed">
    <origin xyz="-0.0953087465 0 0.0753324988" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="pelvis_imu"/>
  </joint>
  <joint name="middle_trunk_imu_fixed_joint" type="fixed">
    <origin xyz="-0.0947557126 0 0.111421781" rpy="0 0 0"/>
    <parent link="middle_trunk"/>
    <child link="middle_trunk_imu"/>
  </joint>
  <joint name="upper_trunk_imu_fixed_joint" type="fixed">
    <origin xyz="0.105253278 0 0.0882584595" rpy="0 0 0"/>
    <parent link="upper_trunk"/>
    <child link="upper_trunk_imu"/>
  </joint>
  <joint name="head_imu_fixed_joint" type="fixed">
    <origin xyz="0.105113912 0 0.146063356" rpy="0 0 0"/>
    <parent link="head"/>
    <child link="head_imu"/>
  </joint>
  <joint name="l_shoulder_pitch" type="revolute">
    <origin xyz="0 0.209180702 0.122507085" rpy="0 0 0"/>
    <parent link="upper_trunk"/>
    <child link="l_shoulder_f1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.04719755" upper="3.14159265" velocity="10" effort="100"/>
  </joint>
  <joint name="l_shoulder_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_shoulder_f1"/>
    <child link="l_shoulder_f2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523598776" upper="3.14159265" velocity="10" effort="90"/>
  </joint>
  <joint name="l_shoulder_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_shoulder_f2"/>
    <child link="l_upper_arm"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.57079633" upper="1.22173048" velocity="10" effort="50"/>
  </joint>
  <joint name="l_elbow" type="revolute">
    <origin xyz="0 0 -0.29129945" rpy="0 0 0"/>
    <parent link="l_upper_arm"/>
    <child link="l_elbow_f1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.0872664626" upper="2.61799388" velocity="10" effort="80"/>
  </joint>
  <joint name="l_forearm_prosup" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_elbow_f1"/>
    <child link="l_forearm"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.3962634" upper="1.3962634" velocity="15" effort="15"/>
  </joint>
  <joint name="l_wrist_pitch" type="revolute">
    <origin xyz="0 0 -0.278063266" rpy="0 0 0"/>
    <parent link="l_forearm"/>
    <child link="l_hand_segment"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1.22173048" upper="1.3962634" velocity="15" effort="20"/>
  </joint>
  <joint name="l_hand_fixed_joint" type="fixed">
    <origin xyz="0 -0.0152334201 -0.0445687124" rpy="0 0 0"/>
    <parent link="l_hand_segment"/>
    <child link="l_hand"/>
  </joint>
  <joint name="l_upper_arm_imu_fixed_joint" type="fixed">
    <origin xyz="0 0.0472525826 -0.145649725" rpy="0 0 0"/>
    <parent link="l_upper_arm"/>
    <child link="l_upper_arm_imu"/>
  </joint>
  <joint name="l_forearm_imu_fixed_joint" type="fixed">
    <origin xyz="0 0.0373935273 -0.208547449" rpy="0 0 0"/>
    <parent link="l_forearm"/>
    <child link="l_forearm_imu"/>
  </joint>
  <joint name="l_hand_imu_fixed_joint" type="fixed">
    <origin xyz="0 0.0152334201 -0.0445687124" rpy="0 0 0"/>
    <parent link="l_hand_segment"/>
    <child link="l_hand_imu"/>
  </joint>
  <joint name="r_shoulder_pitch" type="revolute">
    <origin xyz="0 -0.209180702 0.122507085" rpy="0 0 0"/>
    <parent link="upper_trunk"/>
    <child link="r_shoulder_f1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.04719755" upper="3.14159265" velocity="10" effort="100"/>
  </joint>
  <joint name="r_shoulder_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_shoulder_f1"/>
    <child link="r_shoulder_f2"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.523598776" upper="3.14159265" velocity="10" effort="90"/>
  </joint>
  <joint name="r_shoulder_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_shoulder_f2"/>
    <child link="r_upper_arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079633" upper="1.22173048" velocity="10" effort="50"/>
  </joint>
  <joint name="r_elbow" type="revolute">
    <origin xyz="0 0 -0.29129945" rpy="0 0 0"/>
    <parent link="r_upper_arm"/>
    <child link="r_elbow_f1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.0872664626" upper="2.61799388" velocity="10" effort="80"/>
  </joint>
  <joint name="r_forearm_prosup" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_elbow_f1"/>
    <child link="r_forearm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3962634" upper="1.3962634" velocity="15" effort="15"/>
  </joint>
  <joint name="r_wrist_pitch" type="revolute">
    <origin xyz="0 0 -0.278063266" rpy="0 0 0"/>
    <parent link="r_forearm"/>
    <child link="r_hand_segment"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.22173048" upper="1.3962634" velocity="15" effort="20"/>
  </joint>
  <joint name="r_hand_fixed_joint" type="fixed">
    <origin xyz="0 0.0152334201 -0.0445687124" rpy="0 0 0"/>
    <parent link="r_hand_segment"/>
    <child link="r_hand"/>
  </joint>
  <joint name="r_upper_arm_imu_fixed_joint" type="fixed">
    <origin xyz="0 -0.0472525826 -0.145649725" rpy="0 0 0"/>
    <parent link="r_upper_arm"/>
    <child link="r_upper_arm_imu"/>
  </joint>
  <joint name="r_forearm_imu_fixed_joint" type="fixed">
    <origin xyz="0 -0.0373935273 -0.208547449" rpy="0 0 0"/>
    <parent link="r_forearm"/>
    <child link="r_forearm_imu"/>
  </joint>
  <joint name="r_hand_imu_fixed_joint" type="fixed">
    <origin xyz="0 -0.0152334201 -0.0445687124" rpy="0 0 0"/>
    <parent link="r_hand_segment"/>
    <child link="r_hand_imu"/>
  </joint>
  <joint name="l_hip_pitch" type="revolute">
    <origin xyz="0 0.0900163901 0" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="l_hip_f1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.523598776" upper="2.0943951" velocity="10" effort="250"/>
  </joint>
  <joint name="l_hip_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_hip_f1"/>
    <child link="l_hip_f2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523598776" upper="0.785398163" velocity="10" effort="150"/>
  </joint>
  <joint name="l_hip_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_hip_f2"/>
    <child link="l_thigh"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.785398163" upper="0.785398163" velocity="10" effort="60"/>
  </joint>
  <joint name="l_knee" type="revolute">
    <origin xyz="0 0 -0.436587248" rpy="0 0 0"/>
    <parent link="l_thigh"/>
    <child link="l_shank"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0872664626" upper="2.35619449" velocity="12" effort="250"/>
  </joint>
  <joint name="l_ankle_pitch" type="revolute">
    <origin xyz="0 0 -0.448789355" rpy="0 0 0"/>
    <parent link="l_shank"/>
    <child link="l_ankle_f1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.34906585" upper="0.872664626" velocity="10" effort="200"/>
  </joint>
  <joint name="l_ankle_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_ankle_f1"/>
    <child link="l_foot"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.34906585" upper="0.610865238" velocity="10" effort="60"/>
  </joint>
  <joint name="l_sole_fixed_joint" type="fixed">
    <origin xyz="0.0747306661 0 -0.0702127843" rpy="0 0 0"/>
    <parent link="l_foot"/>
    <child link="l_sole"/>
  </joint>
  <joint name="l_shoe_front_ft_fixed_joint" type="fixed">
    <origin xyz="0.133447618 0 -0.0702127843" rpy="0 0 0"/>
    <parent link="l_foot"/>
    <child link="l_shoe_front_ft"/>
  </joint>
  <joint name="l_shoe_rear_ft_fixed_joint" type="fixed">
    <origin xyz="-0.0106758094 0 -0.0702127843" rpy="0 0 0"/>
    <parent link="l_foot"/>
    <child link="l_shoe_rear_ft"/>
  </joint>
  <joint name="l_thigh_imu_fixed_joint" type="fixed">
    <origin xyz="0 0.0855155706 -0.218293624" rpy="0 0 0"/>
    <parent link="l_thigh"/>
    <child link="l_thigh_imu"/>
  </joint>
  <joint name="l_shank_imu_fixed_joint" type="fixed">
    <origin xyz="0.0481208634 0 -0.179515742" rpy="0 0 0"/>
    <parent link="l_shank"/>
    <child link="l_shank_imu"/>
  </joint>
  <joint name="l_foot_imu_fixed_joint" type="fixed">
    <origin xyz="0.0613859043 0 0" rpy="0 0 0"/>
    <parent link="l_foot"/>
    <child link="l_foot_imu"/>
  </joint>
  <joint name="r_hip_pitch" type="revolute">
    <origin xyz="0 -0.0900163901 0" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="r_hip_f1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.523598776" upper="2.0943951" velocity="10" effort="250"/>
  </joint>
  <joint name="r_hip_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_hip_f1"/>
    <child link="r_hip_f2"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.523598776" upper="0.785398163" velocity="10" effort="150"/>
  </joint>
  <joint name="r_hip_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_hip_f2"/>
    <child link="r_thigh"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398163" upper="0.785398163" velocity="10" effort="60"/>
  </joint>
  <joint name="r_knee" type="revolute">
    <origin xyz="0 0 -0.436587248" rpy="0 0 0"/>
    <parent link="r_thigh"/>
    <child link="r_shank"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0872664626" upper="2.35619449" velocity="12" effort="250"/>
  </joint>
  <joint name="r_ankle_pitch" type="revolute">
    <origin xyz="0 0 -0.448789355" rpy="0 0 0"/>
    <parent link="r_shank"/>
    <child link="r_ankle_f1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.34906585" upper="0.872664626" velocity="10" effort="200"/>
  </joint>
  <joint name="r_ankle_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_ankle_f1"/>
    <child link="r_foot"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.34906585" upper="0.610865238" velocity="10" effort="60"/>
  </joint>
  <joint name="r_sole_fixed_joint" type="fixed">
    <origin xyz="0.0747306661 0 -0.0702127843" rpy="0 0 0"/>
    <parent link="r_foot"/>
    <child link="r_sole"/>
  </joint>
  <joint name="r_shoe_front_ft_fixed_joint" type="fixed">
    <origin xyz="0.133447618 0 -0.0702127843" rpy="0 0 0"/>
    <parent link="r_foot"/>
    <child link="r_shoe_front_ft"/>
  </joint>
  <joint name="r_shoe_rear_ft_fixed_joint" type="fixed">
    <origin xyz="-0.0106758094 0 -0.0702127843" rpy="0 0 0"/>
    <parent link="r_foot"/>
    <child link="r_shoe_rear_ft"/>
  </joint>
  <joint name="r_thigh_imu_fixed_joint" type="fixed">
    <origin xyz="0 -0.0855155706 -0.218293624" rpy="0 0 0"/>
    <parent link="r_thigh"/>
    <child link="r_thigh_imu"/>
  </joint>
  <joint name="r_shank_imu_fixed_joint" type="fixed">
    <origin xyz="0.0481208634 0 -0.179515742" rpy="0 0 0"/>
    <parent link="r_shank"/>
    <child link="r_shank_imu"/>
  </joint>
  <joint name="r_foot_imu_fixed_joint" type="fixed">
    <origin xyz="0.0613859043 0 0" rpy="0 0 0"/>
    <parent link="r_foot"/>
    <child link="r_foot_imu"/>
  </joint>
</robot>
