# A small humanoid (about 1.3 m tall, in the spirit of the H7 the planner was first shown on).
# Lengths in metres, angles in radians. Footstep transitions are written for a LEFT-foot swing relative to the
# RIGHT stance foot (x ahead, y to the left, yaw about +z); the right-foot swing is the mirror image.
name: biped
urdf: biped.urdf
foot: {length: 0.20, width: 0.10}     # sole rectangle, centred on the foothold
stance_width: 0.18                    # nominal distance between the feet's centres
max_step_up: 0.15                     # highest rise between consecutive footholds
max_step_down: 0.15
step_over_height: 0.12                # swing clearance: terrain swept by the swing foot must stay below this
body_radius: 0.25                     # footprint of the body for the mid-tier planner
legs: {hip_width: 0.18, thigh: 0.30, shin: 0.30, ankle_height: 0.05}
footsteps:
  - {dx: 0.00, dy: 0.18, dyaw: 0.0, cost: 0.10}    # close the feet
  - {dx: 0.10, dy: 0.18, dyaw: 0.0, cost: 0.15}    # short
  - {dx: 0.20, dy: 0.18, dyaw: 0.0, cost: 0.25}
  - {dx: 0.30, dy: 0.18, dyaw: 0.0, cost: 0.35}
  - {dx: 0.40, dy: 0.18, dyaw: 0.0, cost: 0.47}    # long: clears a 0.1 m wide obstacle between the feet
  - {dx: -0.10, dy: 0.18, dyaw: 0.0, cost: 0.25}   # back
  - {dx: 0.00, dy: 0.14, dyaw: 0.0, cost: 0.12}    # side in
  - {dx: 0.00, dy: 0.26, dyaw: 0.0, cost: 0.20}    # side out
  - {dx: 0.00, dy: 0.34, dyaw: 0.0, cost: 0.30}
  - {dx: 0.20, dy: 0.26, dyaw: 0.0, cost: 0.35}    # diagonal
  - {dx: 0.10, dy: 0.18, dyaw: 0.30, cost: 0.20}   # turning
  - {dx: 0.20, dy: 0.20, dyaw: 0.30, cost: 0.30}
  - {dx: 0.00, dy: 0.20, dyaw: 0.50, cost: 0.20}
  - {dx: 0.05, dy: 0.22, dyaw: 0.70, cost: 0.30}
  - {dx: 0.25, dy: 0.18, dyaw: 0.15, cost: 0.32}
  - {dx: 0.35, dy: 0.20, dyaw: 0.20, cost: 0.44}
  - {dx: 0.10, dy: 0.16, dyaw: -0.25, cost: 0.20}  # turning in
  - {dx: 0.30, dy: 0.18, dyaw: -0.10, cost: 0.38}
  - {dx: 0.00, dy: 0.16, dyaw: -0.35, cost: 0.22}
