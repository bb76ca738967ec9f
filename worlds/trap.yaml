# Laid out by scripts/make_worlds.py.
version: 1
name: trap
description: Open floor with a cup-shaped obstacle between start and goal (paper Fig. 6).
size: [14.0, 12.0]
wall_height: 2.5
wall_thickness: 0.2
walls:
- [[0.0, 0.0], [14.0, 0.0]]
- [[14.0, 0.0], [14.0, 12.0]]
- [[14.0, 12.0], [0.0, 12.0]]
- [[0.0, 12.0], [0.0, 0.0]]
obstacles:
- shape: box
  center: [6.5, 3.0]
  size: [3.0, 0.2, 1.0]
- shape: box
  center: [6.5, 9.0]
  size: [3.0, 0.2, 1.0]
- shape: box
  center: [8.0, 6.0]
  size: [0.2, 6.2, 1.0]
graph:
  vertices:
    west: [2.0, 6.0]
    north: [7.0, 10.8]
    east: [12.5, 6.0]
  edges: [[west, north], [north, east]]
start:
  position: [3.0, 6.0]
  yaw: 0.0
goal:
  position: [11.5, 6.0]
