# The paper's scenario (Rapetti et al., ICRA 2023, Section IV): a humanoid robot and a
# person lift a 4 kg box together. The format is documented in README.md beside this file;
# every parameter left out takes the paper's value.
name: paper
gravity: [0, 0, -9.81]

agents:
  robot:
    urdf: ../robots/ergolift_humanoid.urdf
    base: root_link
    # The 22 joints the paper drives, in the order of the velocity vector.
    driven_joints: [torso_roll, torso_yaw,
                    l_shoulder_pitch, l_shoulder_roll, l_shoulder_yaw, l_elbow,
                    r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow,
                    l_hip_pitch, l_hip_roll, l_hip_yaw, l_knee, l_ankle_pitch, l_ankle_roll,
                    r_hip_pitch, r_hip_roll, r_hip_yaw, r_knee, r_ankle_pitch, r_ankle_roll]
    # The other 10, held by their position controllers (the real robot holds torso_pitch).
    held_joints: {torso_pitch: -0.1589, neck_pitch: 0.0, neck_roll: 0.0, neck_yaw: 0.0,
                  l_wrist_prosup: 0.0, l_wrist_pitch: 0.0, l_wrist_yaw: 0.0,
                  r_wrist_prosup: 0.0, r_wrist_pitch: 0.0, r_wrist_yaw: 0.0}
  human:
    urdf: ../humans/human_m_180cm_75kg.urdf
    base: pelvis
    # The 29 joints of the person's model, all estimated from the suit.
    driven_joints: [lumbar_roll, lumbar_pitch, lumbar_yaw, thorax_pitch, neck_pitch,
                    l_shoulder_pitch, l_shoulder_roll, l_shoulder_yaw, l_elbow,
                    l_forearm_prosup, l_wrist_pitch,
                    r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow,
                    r_forearm_prosup, r_wrist_pitch,
                    l_hip_pitch, l_hip_roll, l_hip_yaw, l_knee, l_ankle_pitch, l_ankle_roll,
                    r_hip_pitch, r_hip_roll, r_hip_yaw, r_knee, r_ankle_pitch, r_ankle_roll]
  object:
    urdf: ../objects/box_4kg.urdf
    base: box

# Feet against the ground (closed-form contact wrench cone of the sole rectangle) and hands
# against the box handles (grasp cone with a minimum compression into the box).
contacts:
  - {name: robot_left_foot, type: foot, agent: robot, frame: l_sole,
     friction: 0.3333333333333333, torsional_friction: 0.013333333333333334,
     min_normal_force: 10.0, sole: {x: [-0.07, 0.12], y: [-0.045, 0.05]}}
  - {name: robot_right_foot, type: foot, agent: robot, frame: r_sole,
     friction: 0.3333333333333333, torsional_friction: 0.013333333333333334,
     min_normal_force: 10.0, sole: {x: [-0.07, 0.12], y: [-0.05, 0.045]}}
  - {name: robot_left_hand, type: grasp, agent: robot, frame: l_hand,
     object: {agent: object, frame: robot_left_handle},
     friction: 0.3333333333333333, min_normal_force: 20.0,
     sole: {x: [-0.04, 0.04], y: [-0.01, 0.01]}, normal: [0, 0, 1]}
  - {name: robot_right_hand, type: grasp, agent: robot, frame: r_hand,
     object: {agent: object, frame: robot_right_handle},
     friction: 0.3333333333333333, min_normal_force: 20.0,
     sole: {x: [-0.04, 0.04], y: [-0.01, 0.01]}, normal: [0, 0, 1]}
  - {name: human_left_foot, type: foot, agent: human, frame: l_sole,
     friction: 0.3333333333333333, torsional_friction: 0.013333333333333334,
     min_normal_force: 10.0, sole: {x: [-0.13, 0.13], y: [-0.055, 0.055]}}
  - {name: human_right_foot, type: foot, agent: human, frame: r_sole,
     friction: 0.3333333333333333, torsional_friction: 0.013333333333333334,
     min_normal_force: 10.0, sole: {x: [-0.13, 0.13], y: [-0.055, 0.055]}}
  - {name: human_left_hand, type: grasp, agent: human, frame: l_hand,
     object: {agent: object, frame: human_left_handle},
     friction: 0.3333333333333333, min_normal_force: 20.0,
     sole: {x: [-0.04, 0.04], y: [-0.01, 0.01]}, normal: [0, 0, 1]}
  - {name: human_right_hand, type: grasp, agent: human, frame: r_hand,
     object: {agent: object, frame: human_right_handle},
     friction: 0.3333333333333333, min_normal_force: 20.0,
     sole: {x: [-0.04, 0.04], y: [-0.01, 0.01]}, normal: [0, 0, 1]}

# The paper's and the authors' values (these are also the defaults).
parameters:
  control_period: 0.001
  robot_momentum_gain: [50, 50, 100, 0.25, 0.25, 0.25]
  object_pose_kp: [50, 50, 100, 1.25, 2.5, 1.25]
  advancement_gain: 3000
  advancement_max_step: 0.5
  reference_heights: [0.35, 0.75]
