# Laid out by scripts/make_worlds.py.
version: 1
name: temporary_blockage
description: Two east-west halls; a crowd stands in the short (north) one from 1 s to 35 s and then leaves. With route.expiry_s set (e.g. 20) the robot comes back to the short hall.
size: [16.0, 12.0]
wall_height: 2.5
wall_thickness: 0.2
walls:
- [[0.0, 0.0], [16.0, 0.0]]
- [[16.0, 0.0], [16.0, 12.0]]
- [[16.0, 12.0], [0.0, 12.0]]
- [[0.0, 12.0], [0.0, 0.0]]
- [[2.0, 2.0], [14.0, 2.0]]
- [[14.0, 2.0], [14.0, 10.0]]
- [[14.0, 10.0], [2.0, 10.0]]
- [[2.0, 10.0], [2.0, 2.0]]
obstacles: []
graph:
  vertices:
    w0: [1.0, 1.0]
    e0: [15.0, 1.0]
    m0: [8.0, 1.0]
    w1: [1.0, 11.0]
    e1: [15.0, 11.0]
    m1: [8.0, 11.0]
  edges:
  - [w0, m0]
  - [m0, e0]
  - [w1, m1]
  - [m1, e1]
  - [w0, w1]
  - [e0, e1]
start:
  position: [1.0, 8.0]
  yaw: 1.571
goal:
  position: [14.8, 11.0]
events:
- at: 1.0
  add:
    shape: box
    center: [5.0, 11.0]
    size: [1.0, 1.8, 1.7]
  id: crowd
- {at: 35.0, remove: crowd}
