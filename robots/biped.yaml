# A small humanoid (about 1.3 m tall, in the spirit of the H7 the planner was first shown on).
# Lengths in metres, angles in radians. Footstep transitions are written for a LEFT-foot swing relative to the
# RIGHT stance foot (x ahead, y to the left, yaw about +z); the right-foot swing is the mirror image.
name: biped
description: A 1.3 m kinematic humanoid with 0.20 x 0.10 m feet; steps up or down 0.15 m and over 0.12 m.
urdf: biped.urdf
base_link: pelvis                     # the URDF's root link; its frame is the pelvis frame
sensor_link: sensor                   # the raycasts start here (the head)
foot: {length: 0.20, width: 0.10}     # sole rectangle, centred on the foothold
stance_width: 0.18                    # nominal distance between the feet's centres
max_step_up: 0.15                     # highest rise between consecutive footholds
max_step_down: 0.15
step_over_height: 0.12                # swing clearance: terrain swept by the swing foot must stay below this
body_radius: 0.25                     # body footprint: mid-tier clearance; footstep body disc around the pelvis
# body_box: {length: 0.3, width: 0.5}  # optional: a box body footprint for the footstep planner instead of the disc
legs:                                 # the revolute joints from hip to ankle, and the link at the sole centre
  left:
    joints: [left_hip_yaw, left_hip_roll, left_hip_pitch, left_knee, left_ankle_pitch, left_ankle_roll]
    sole_link: left_sole
  right:
    joints: [right_hip_yaw, right_hip_roll, right_hip_pitch, right_knee, right_ankle_pitch, right_ankle_roll]
    sole_link: right_sole
footsteps:
  # On the planner's lattice (0.04 m, 16 yaw bins of 0.3927 rad) these values are exact for a straight stance.
  - {dx: 0.00, dy: 0.20, dyaw: 0.0, cost: 0.10}    # close the feet
  - {dx: 0.12, dy: 0.20, dyaw: 0.0, cost: 0.16}    # short
  - {dx: 0.20, dy: 0.20, dyaw: 0.0, cost: 0.25}
  - {dx: 0.32, dy: 0.20, dyaw: 0.0, cost: 0.37}
  - {dx: 0.40, dy: 0.20, dyaw: 0.0, cost: 0.47}    # long: clears a 0.1 m wide obstacle between the feet
  - {dx: -0.12, dy: 0.20, dyaw: 0.0, cost: 0.28}   # back
  - {dx: 0.00, dy: 0.16, dyaw: 0.0, cost: 0.12}    # side in
  - {dx: 0.00, dy: 0.28, dyaw: 0.0, cost: 0.20}    # side out
  - {dx: 0.00, dy: 0.36, dyaw: 0.0, cost: 0.30}
  - {dx: 0.20, dy: 0.28, dyaw: 0.0, cost: 0.35}    # diagonal
  - {dx: 0.12, dy: 0.20, dyaw: 0.3927, cost: 0.20}   # turning out
  - {dx: 0.20, dy: 0.20, dyaw: 0.3927, cost: 0.30}
  - {dx: 0.00, dy: 0.20, dyaw: 0.3927, cost: 0.18}
  - {dx: 0.04, dy: 0.24, dyaw: 0.7854, cost: 0.30}
  - {dx: 0.28, dy: 0.20, dyaw: 0.3927, cost: 0.36}
  - {dx: 0.12, dy: 0.16, dyaw: -0.3927, cost: 0.22}  # turning in
  - {dx: 0.28, dy: 0.20, dyaw: -0.3927, cost: 0.40}
  - {dx: 0.00, dy: 0.16, dyaw: -0.3927, cost: 0.20}
  - {dx: 0.00, dy: 0.20, dyaw: -0.7854, cost: 0.30}
