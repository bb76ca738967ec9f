# Laid out by scripts/make_worlds.py.
version: 1
name: double_blocked
description: Three east-west halls; the middle and the north one are blocked, so the robot must backtrack to reach the south one.
size: [30.0, 17.0]
wall_height: 2.5
wall_thickness: 0.2
walls:
- [[0.0, 0.0], [30.0, 0.0]]
- [[30.0, 0.0], [30.0, 17.0]]
- [[30.0, 17.0], [0.0, 17.0]]
- [[0.0, 17.0], [0.0, 0.0]]
- [[2.0, 2.0], [28.0, 2.0]]
- [[28.0, 2.0], [28.0, 9.0]]
- [[28.0, 9.0], [2.0, 9.0]]
- [[2.0, 9.0], [2.0, 2.0]]
- [[2.0, 11.0], [28.0, 11.0]]
- [[28.0, 11.0], [28.0, 15.0]]
- [[28.0, 15.0], [2.0, 15.0]]
- [[2.0, 15.0], [2.0, 11.0]]
obstacles:
- shape: box
  center: [11.55, 10.0]
  size: [0.8, 1.8, 1.4]
  id: crates_1_0
- shape: box
  center: [12.45, 10.0]
  size: [0.8, 1.8, 1.4]
  id: crates_1_1
- shape: box
  center: [11.55, 16.0]
  size: [0.8, 1.8, 1.4]
  id: crates_2_0
- shape: box
  center: [12.45, 16.0]
  size: [0.8, 1.8, 1.4]
  id: crates_2_1
graph:
  vertices:
    w0: [1.0, 1.0]
    e0: [29.0, 1.0]
    m0: [15.0, 1.0]
    w1: [1.0, 10.0]
    e1: [29.0, 10.0]
    m1: [15.0, 10.0]
    w2: [1.0, 16.0]
    e2: [29.0, 16.0]
    m2: [15.0, 16.0]
  edges:
  - [w0, m0]
  - [m0, e0]
  - [w1, m1]
  - [m1, e1]
  - [w0, w1]
  - [e0, e1]
  - [w2, m2]
  - [m2, e2]
  - [w1, w2]
  - [e1, e2]
start:
  position: [1.2, 10.0]
  yaw: 0.0
goal:
  position: [28.8, 10.0]
