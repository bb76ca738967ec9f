# Laid out by scripts/make_worlds.py.
version: 1
name: sealed_room
description: 'Unreachable by design: the goal lies in a room with no door (the run must end with no_route in bounded steps).'
size: [16.0, 8.0]
wall_height: 2.5
wall_thickness: 0.2
walls:
- [[0.0, 0.0], [16.0, 0.0]]
- [[16.0, 0.0], [16.0, 8.0]]
- [[16.0, 8.0], [0.0, 8.0]]
- [[0.0, 8.0], [0.0, 0.0]]
- [[10.0, 0.0], [10.0, 8.0]]
graph:
  vertices:
    west: [1.0, 4.0]
    mid: [5.0, 4.0]
    east: [9.0, 4.0]
  edges: [[west, mid], [mid, east]]
start:
  position: [1.5, 4.0]
  yaw: 0.0
goal:
  position: [13.0, 4.0]
