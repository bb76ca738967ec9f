# Laid out by scripts/make_worlds.py.
version: 1
name: rough_terrain
description: 'A corridor over rough ground: a ramp up near the robot''s slope limit and back down, a rubble field, and a trench crossed on stepping stones.'
size: [17.0, 3.0]
wall_height: 2.0
wall_thickness: 0.2
walls:
- [[0.0, 0.0], [17.0, 0.0]]
- [[17.0, 0.0], [17.0, 3.0]]
- [[17.0, 3.0], [0.0, 3.0]]
- [[0.0, 3.0], [0.0, 0.0]]
ramps:
- id: up
  from: [2.0, 1.5]
  to: [4.4, 1.5]
  width: 3.0
  rise: 0.462
- id: down
  from: [4.4, 1.5]
  to: [6.8, 1.5]
  width: 3.0
  rise: -0.462
  base: 0.462
heightfields:
- id: rubble
  center: [9.0, 1.5]
  size: [2.4, 3.0]
  rubble: {seed: 3, max_height: 0.07, bump_size: 0.3}
pits:
- id: trench
  center: [12.6, 1.5]
  size: [1.2, 3.0]
  depth: 0.5
obstacles:
- shape: box
  center: [12.2, 1.5]
  size: [0.3, 0.5, 0.55]
  base: -0.5
- shape: box
  center: [12.6, 1.5]
  size: [0.3, 0.5, 0.55]
  base: -0.5
- shape: box
  center: [13.0, 1.5]
  size: [0.3, 0.5, 0.55]
  base: -0.5
graph:
  vertices:
    west: [1.0, 1.5]
    east: [16.0, 1.5]
  edges: [[west, east]]
start:
  position: [1.0, 1.5]
  yaw: 0.0
goal:
  position: [15.8, 1.5]
