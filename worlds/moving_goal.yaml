# Laid out by scripts/make_worlds.py.
version: 1
name: moving_goal
description: A room around a central block; the goal jumps to the north-east corner at 12 s and to the north-west corner at 30 s.
size: [12.0, 8.0]
wall_height: 2.5
wall_thickness: 0.2
walls:
- [[0.0, 0.0], [12.0, 0.0]]
- [[12.0, 0.0], [12.0, 8.0]]
- [[12.0, 8.0], [0.0, 8.0]]
- [[0.0, 8.0], [0.0, 0.0]]
- [[4.0, 3.0], [8.0, 3.0]]
- [[8.0, 3.0], [8.0, 5.0]]
- [[8.0, 5.0], [4.0, 5.0]]
- [[4.0, 5.0], [4.0, 3.0]]
graph:
  vertices:
    sw: [2.0, 1.5]
    se: [10.0, 1.5]
    ne: [10.0, 6.5]
    nw: [2.0, 6.5]
  edges:
  - [sw, se]
  - [se, ne]
  - [ne, nw]
  - [nw, sw]
start:
  position: [1.5, 1.5]
  yaw: 0.0
goal:
  position: [10.5, 1.5]
events:
- at: 12.0
  goal:
    position: [10.5, 6.5]
- at: 30.0
  goal:
    position: [1.5, 6.5]
