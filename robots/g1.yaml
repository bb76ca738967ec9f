# Unitree G1 (23 degrees of freedom, about 1.3 m tall), from unitreerobotics/unitree_ros (BSD 3-Clause,
# g1/LICENSE). Written by scripts/make_g1_bundle.py; edit that script, not this file.
# Lengths in metres, angles in radians; footsteps as in biped.yaml (left swing relative to the right stance).
name: g1
description: Unitree G1 (1.3 m, 23 joints, lidar on the head), numerical leg IK; steps up or down 0.08 m.
urdf: g1/g1_23dof.urdf
base_link: pelvis
sensor_link: mid360_link              # the head's lidar: the raycasts start here
foot: {length: 0.18, width: 0.07}     # the four contact spheres of ankle_roll_link
stance_width: 0.24                    # the hips are 0.24 m apart
max_step_up: 0.08                     # the ankle's dorsiflexion limit (-0.87 rad) bounds the rise
max_step_down: 0.08
step_over_height: 0.12
body_radius: 0.25
legs:
  left:
    joints: [left_hip_pitch_joint, left_hip_roll_joint, left_hip_yaw_joint, left_knee_joint,
             left_ankle_pitch_joint, left_ankle_roll_joint]
    sole_link: left_ankle_roll_link
    sole_offset: [0.035, 0.0, -0.035]
  right:
    joints: [right_hip_pitch_joint, right_hip_roll_joint, right_hip_yaw_joint, right_knee_joint,
             right_ankle_pitch_joint, right_ankle_roll_joint]
    sole_link: right_ankle_roll_link
    sole_offset: [0.035, 0.0, -0.035]
home:                                 # knees bent; arms down, elbows bent
  left_hip_pitch_joint: -0.30
  left_knee_joint: 0.60
  left_ankle_pitch_joint: -0.30
  right_hip_pitch_joint: -0.30
  right_knee_joint: 0.60
  right_ankle_pitch_joint: -0.30
  left_shoulder_roll_joint: 0.20
  right_shoulder_roll_joint: -0.20
  left_elbow_joint: 0.90
  right_elbow_joint: 0.90
footsteps:
  - {dx: 0.00, dy: 0.24, dyaw: 0.0, cost: 0.10}    # close the feet
  - {dx: 0.12, dy: 0.24, dyaw: 0.0, cost: 0.16}    # short
  - {dx: 0.20, dy: 0.24, dyaw: 0.0, cost: 0.25}
  - {dx: 0.28, dy: 0.24, dyaw: 0.0, cost: 0.33}    # long: clears the bar between the feet
  - {dx: -0.08, dy: 0.24, dyaw: 0.0, cost: 0.24}   # back
  - {dx: 0.00, dy: 0.20, dyaw: 0.0, cost: 0.12}    # side in
  - {dx: 0.00, dy: 0.32, dyaw: 0.0, cost: 0.20}    # side out
  - {dx: 0.00, dy: 0.36, dyaw: 0.0, cost: 0.26}
  - {dx: 0.20, dy: 0.32, dyaw: 0.0, cost: 0.35}    # diagonal
  - {dx: 0.12, dy: 0.24, dyaw: 0.3927, cost: 0.20}   # turning out
  - {dx: 0.20, dy: 0.24, dyaw: 0.3927, cost: 0.30}
  - {dx: 0.00, dy: 0.24, dyaw: 0.3927, cost: 0.18}
  - {dx: 0.04, dy: 0.28, dyaw: 0.7854, cost: 0.30}
  - {dx: 0.24, dy: 0.24, dyaw: 0.3927, cost: 0.34}
  - {dx: 0.12, dy: 0.20, dyaw: -0.3927, cost: 0.22}  # turning in
  - {dx: 0.24, dy: 0.24, dyaw: -0.3927, cost: 0.38}
  - {dx: 0.00, dy: 0.20, dyaw: -0.3927, cost: 0.20}
  - {dx: 0.04, dy: 0.24, dyaw: -0.7854, cost: 0.30}
