# CAN drives of the paper's robot (22 driven joints at the 1 kHz loop): one CAN FD bus per
# limb and one for the torso, 1 Mbit/s arbitration and 5 Mbit/s data phase, the commands
# of a bus packed into one frame. To be merged into paper.yaml as its top-level `drives:`
# section. Format: firmware/platform/README.md. Check it with `ergolift-can-plan <file>`.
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
