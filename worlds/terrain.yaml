# Laid out by scripts/make_worlds.py.
version: 1
name: terrain
description: A corridor with a low bar that must be stepped over, stairs up and down filling its width, and a platform to step onto.
size: [17.0, 4.0]
wall_height: 2.0
wall_thickness: 0.2
walls:
- [[0.0, 0.0], [17.0, 0.0]]
- [[17.0, 0.0], [17.0, 4.0]]
- [[17.0, 4.0], [0.0, 4.0]]
- [[0.0, 4.0], [0.0, 0.0]]
obstacles:
- shape: box
  center: [3.5, 2.0]
  size: [0.06, 3.9, 0.08]
  id: bar
- shape: box
  center: [13.5, 2.0]
  size: [1.2, 1.2, 0.1]
  id: platform
stairs:
- start: [6.0, 2.0]
  yaw: 0.0
  width: 3.9
  steps: 4
  rise: 0.08
  run: 0.3
  landing: 1.2
  down: true
graph:
  vertices:
    west: [1.0, 2.0]
    east: [16.0, 2.0]
  edges: [[west, east]]
start:
  position: [1.0, 2.0]
  yaw: 0.0
goal:
  position: [15.8, 2.0]
