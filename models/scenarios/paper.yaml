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
# against the box handles (grasp cone with a minimum compression into the box). The robot
# holds the handles at a point (README.md, "Grasps"): with rigid grasps its 24 contact rows
# would exceed its 22 joints and leave the postural task no null space.
contacts:
  - {name: robot_left_foot, type: foot, agent: robot, frame: l_sole,
     friction: 0.3333333333333333, torsional_friction: 0.013333333333333334,
     min_normal_force: 10.0, sole: {x: [-0.07, 0.12], y: [-0.045, 0.05]}}
  - {name: robot_right_foot, type: foot, agent: robot, frame: r_sole,
     friction: 0.3333333333333333, torsional_friction: 0.013333333333333334,
     min_normal_force: 10.0, sole: {x: [-0.07, 0.12], y: [-0.05, 0.045]}}
  - {name: robot_left_hand, type: grasp, agent: robot, frame: l_hand,
     object: {agent: object, frame: robot_left_handle}, hold: point,
     friction: 0.3333333333333333, min_normal_force: 20.0,
     sole: {x: [-0.04, 0.04], y: [-0.01, 0.01]}, normal: [0, 0, 1]}
  - {name: robot_right_hand, type: grasp, agent: robot, frame: r_hand,
     object: {agent: object, frame: robot_right_handle}, hold: point,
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

# The paper's and the authors' values (these are also the defaults), but for the robot's
# posture: the angular momentum reference carries the posture's error (0 in the paper), with
# an angular K_d to match (0.25 in the paper; 32 with 16 damps the posture at 0.71). Without
# it the trunk pitched over the hips and the elbows folded past their limits in the lift
# (models/scenarios/README.md).
parameters:
  control_period: 0.001
  robot_momentum_gain: [50, 50, 100, 32, 32, 32]
  robot_posture_momentum_gain: 16
  object_pose_kp: [50, 50, 100, 1.25, 2.5, 1.25]
  advancement_gain: 3000
  advancement_max_step: 0.5
  reference_heights: [0.35, 0.75]

# The robot computer's CAN drives (read by firmware/platform; format in
# firmware/platform/README.md): one CAN FD bus per limb and one for the torso.
drives:
  loop_rate: 1000             # Hz, one SYNC and one set of PDOs per control cycle
  load_limit: 0.70            # largest accepted bus load per cycle
  bit_stuffing: worst_case    # bus load counted with the worst-case stuff bits
  heartbeat_period: 0.05      # s, producer heartbeat time of every drive (0x1017)
  heartbeat_timeout: 0.15     # s, the master declares the drive lost after this
  feedback_timeout_cycles: 3  # cycles without complete TPDOs before "feedback missing"
  buses:
    - {name: torso,     interface: can0, kind: canfd, bitrate: 1000000, data_bitrate: 5000000,
       pack_commands: true}
    - {name: left_arm,  interface: can1, kind: canfd, bitrate: 1000000, data_bitrate: 5000000,
       pack_commands: true}
    - {name: right_arm, interface: can2, kind: canfd, bitrate: 1000000, data_bitrate: 5000000,
       pack_commands: true}
    - {name: left_leg,  interface: can3, kind: canfd, bitrate: 1000000, data_bitrate: 5000000,
       pack_commands: true}
    - {name: right_leg, interface: can4, kind: canfd, bitrate: 1000000, data_bitrate: 5000000,
       pack_commands: true}
  # counts_per_revolution: motor encoder counts a motor turn; gear_ratio: motor turns a joint
  # turn; rated_torque: motor rated torque 0x6076 [N m]; sign: joint direction of a positive
  # drive value; offset: joint angle at zero counts [rad]. Right-side roll and yaw joints
  # are mounted mirrored (sign -1).
  joints:
    torso_roll:       {bus: torso,     node: 1, counts_per_revolution: 16384, gear_ratio: 160, rated_torque: 0.50, sign: 1, offset: 0.0}
    torso_yaw:        {bus: torso,     node: 2, counts_per_revolution: 16384, gear_ratio: 160, rated_torque: 0.50, sign: 1, offset: 0.0}
    l_shoulder_pitch: {bus: left_arm,  node: 1, counts_per_revolution: 16384, gear_ratio: 100, rated_torque: 0.30, sign: 1, offset: 0.0}
    l_shoulder_roll:  {bus: left_arm,  node: 2, counts_per_revolution: 16384, gear_ratio: 100, rated_torque: 0.30, sign: 1, offset: 0.0}
    l_shoulder_yaw:   {bus: left_arm,  node: 3, counts_per_revolution: 16384, gear_ratio: 100, rated_torque: 0.20, sign: 1, offset: 0.0}
    l_elbow:          {bus: left_arm,  node: 4, counts_per_revolution: 16384, gear_ratio: 100, rated_torque: 0.20, sign: 1, offset: 0.0}
    r_shoulder_pitch: {bus: right_arm, node: 1, counts_per_revolution: 16384, gear_ratio: 100, rated_torque: 0.30, sign: 1, offset: 0.0}
    r_shoulder_roll:  {bus: right_arm, node: 2, counts_per_revolution: 16384, gear_ratio: 100, rated_torque: 0.30, sign: -1, offset: 0.0}
    r_shoulder_yaw:   {bus: right_arm, node: 3, counts_per_revolution: 16384, gear_ratio: 100, rated_torque: 0.20, sign: -1, offset: 0.0}
    r_elbow:          {bus: right_arm, node: 4, counts_per_revolution: 16384, gear_ratio: 100, rated_torque: 0.20, sign: 1, offset: 0.0}
    l_hip_pitch:      {bus: left_leg,  node: 1, counts_per_revolution: 16384, gear_ratio: 160, rated_torque: 0.60, sign: 1, offset: 0.0}
    l_hip_roll:       {bus: left_leg,  node: 2, counts_per_revolution: 16384, gear_ratio: 160, rated_torque: 0.60, sign: 1, offset: 0.0}
    l_hip_yaw:        {bus: left_leg,  node: 3, counts_per_revolution: 16384, gear_ratio: 100, rated_torque: 0.30, sign: 1, offset: 0.0}
    l_knee:           {bus: left_leg,  node: 4, counts_per_revolution: 16384, gear_ratio: 160, rated_torque: 0.60, sign: 1, offset: 0.0}
    l_ankle_pitch:    {bus: left_leg,  node: 5, counts_per_revolution: 16384, gear_ratio: 100, rated_torque: 0.50, sign: 1, offset: 0.0}
    l_ankle_roll:     {bus: left_leg,  node: 6, counts_per_revolution: 16384, gear_ratio: 100, rated_torque: 0.30, sign: 1, offset: 0.0}
    r_hip_pitch:      {bus: right_leg, node: 1, counts_per_revolution: 16384, gear_ratio: 160, rated_torque: 0.60, sign: 1, offset: 0.0}
    r_hip_roll:       {bus: right_leg, node: 2, counts_per_revolution: 16384, gear_ratio: 160, rated_torque: 0.60, sign: -1, offset: 0.0}
    r_hip_yaw:        {bus: right_leg, node: 3, counts_per_revolution: 16384, gear_ratio: 100, rated_torque: 0.30, sign: -1, offset: 0.0}
    r_knee:           {bus: right_leg, node: 4, counts_per_revolution: 16384, gear_ratio: 160, rated_torque: 0.60, sign: 1, offset: 0.0}
    r_ankle_pitch:    {bus: right_leg, node: 5, counts_per_revolution: 16384, gear_ratio: 100, rated_torque: 0.50, sign: 1, offset: 0.0}
    r_ankle_roll:     {bus: right_leg, node: 6, counts_per_revolution: 16384, gear_ratio: 100, rated_torque: 0.30, sign: -1, offset: 0.0}
