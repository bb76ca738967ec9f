# Laid out by scripts/make_worlds.py.
version: 1
name: stepping_stones
description: A pit wider than any step across the hall, crossable only on a row of stepping stones.
size: [9.0, 3.0]
wall_height: 2.0
wall_thickness: 0.2
walls:
- [[0.0, 0.0], [9.0, 0.0]]
- [[9.0, 0.0], [9.0, 3.0]]
- [[9.0, 3.0], [0.0, 3.0]]
- [[0.0, 3.0], [0.0, 0.0]]
pits:
- id: pit
  center: [4.5, 1.5]
  size: [2.0, 3.0]
  depth: 0.6
obstacles:
- shape: box
  center: [3.7, 1.5]
  size: [0.3, 0.5, 0.65]
  base: -0.6
- shape: box
  center: [4.1, 1.5]
  size: [0.3, 0.5, 0.65]
  base: -0.6
- shape: box
  center: [4.5, 1.5]
  size: [0.3, 0.5, 0.65]
  base: -0.6
- shape: box
  center: [4.9, 1.5]
  size: [0.3, 0.5, 0.65]
  base: -0.6
- shape: box
  center: [5.3, 1.5]
  size: [0.3, 0.5, 0.65]
  base: -0.6
graph:
  vertices:
    west: [1.0, 1.5]
    east: [8.0, 1.5]
  edges: [[west, east]]
start:
  position: [1.0, 1.5]
  yaw: 0.0
goal:
  position: [8.0, 1.5]
