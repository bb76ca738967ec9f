# Laid out by scripts/make_worlds.py.
version: 1
name: blocked_hallway
description: Two east-west halls; the short one is blocked wall to wall by crates too tall to step over.
size: [30.0, 12.0]
wall_height: 2.5
wall_thickness: 0.2
walls:
- [[0.0, 0.0], [30.0, 0.0]]
- [[30.0, 0.0], [30.0, 12.0]]
- [[30.0, 12.0], [0.0, 12.0]]
- [[0.0, 12.0], [0.0, 0.0]]
- [[2.0, 2.0], [28.0, 2.0]]
- [[28.0, 2.0], [28.0, 10.0]]
- [[28.0, 10.0], [2.0, 10.0]]
- [[2.0, 10.0], [2.0, 2.0]]
obstacles:
- shape: box
  center: [11.55, 11.0]
  size: [0.8, 1.8, 1.4]
  id: crates_1_0
- shape: box
  center: [12.45, 11.0]
  size: [0.8, 1.8, 1.4]
  id: crates_1_1
graph:
  vertices:
    w0: [1.0, 1.0]
    e0: [29.0, 1.0]
    m0: [15.0, 1.0]
    w1: [1.0, 11.0]
    e1: [29.0, 11.0]
    m1: [15.0, 11.0]
  edges:
  - [w0, m0]
  - [m0, e0]
  - [w1, m1]
  - [m1, e1]
  - [w0, w1]
  - [e0, e1]
start:
  position: [1.2, 11.0]
  yaw: 0.0
goal:
  position: [28.8, 11.0]
