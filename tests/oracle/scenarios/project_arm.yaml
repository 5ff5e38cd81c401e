# Fixed-base chain for the comparison with Orocos KDL: the project's humanoid's right arm
# from the chest to the hand (all 7 joints driven, neck and left arm held at non-zero values).
name: project_arm
gravity: [0, 0, -9.81]

agents:
  robot:
    urdf: ../../../models/robots/ergolift_humanoid.urdf
    base: chest
    floating_base: false
    driven_joints: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow,
                    r_wrist_prosup, r_wrist_pitch, r_wrist_yaw]
    held_joints: {neck_pitch: 0.1, neck_roll: -0.05, neck_yaw: 0.2,
                  l_shoulder_pitch: -0.3, l_shoulder_roll: 0.4, l_shoulder_yaw: 0.1,
                  l_elbow: 0.6, l_wrist_prosup: 0.0, l_wrist_pitch: 0.1, l_wrist_yaw: -0.1}
  # ergolift_generate emits headers for all three agents: a human without joints (fixed at
  # a leaf link) and the box complete the scenario; the KDL test uses only the robot.
  human:
    urdf: ../../../models/humans/human_m_180cm_75kg.urdf
    base: r_foot_imu
    floating_base: false
    driven_joints: []
  object:
    urdf: ../../../models/objects/box_4kg.urdf
    base: box
