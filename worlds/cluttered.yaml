# Laid out by scripts/make_worlds.py.
version: 1
name: cluttered
description: A grid of 3 m halls strewn with boxes and bins; many are low enough to step on or over.
size: [30.0, 20.0]
wall_height: 2.5
wall_thickness: 0.2
walls:
- [[0.0, 0.0], [30.0, 0.0]]
- [[30.0, 0.0], [30.0, 20.0]]
- [[30.0, 20.0], [0.0, 20.0]]
- [[0.0, 20.0], [0.0, 0.0]]
- [[3.0, 3.0], [13.5, 3.0]]
- [[13.5, 3.0], [13.5, 8.5]]
- [[13.5, 8.5], [3.0, 8.5]]
- [[3.0, 8.5], [3.0, 3.0]]
- [[3.0, 11.5], [13.5, 11.5]]
- [[13.5, 11.5], [13.5, 17.0]]
- [[13.5, 17.0], [3.0, 17.0]]
- [[3.0, 17.0], [3.0, 11.5]]
- [[16.5, 3.0], [27.0, 3.0]]
- [[27.0, 3.0], [27.0, 8.5]]
- [[27.0, 8.5], [16.5, 8.5]]
- [[16.5, 8.5], [16.5, 3.0]]
- [[16.5, 11.5], [27.0, 11.5]]
- [[27.0, 11.5], [27.0, 17.0]]
- [[27.0, 17.0], [16.5, 17.0]]
- [[16.5, 17.0], [16.5, 11.5]]
obstacles:
- shape: box
  center: [5.55, 1.116]
  size: [0.541, 0.611, 0.12]
  yaw: 2.25
- shape: box
  center: [8.925, 2.248]
  size: [0.644, 0.667, 0.06]
  yaw: 0.084
- shape: cylinder
  center: [12.3, 1.473]
  radius: 0.25
  height: 0.8
- shape: box
  center: [5.55, 9.217]
  size: [0.302, 0.632, 0.12]
  yaw: 3.089
- shape: box
  center: [8.925, 9.668]
  size: [0.582, 0.42, 0.12]
  yaw: 2.327
- shape: cylinder
  center: [12.3, 9.604]
  radius: 0.25
  height: 0.8
- shape: box
  center: [5.55, 19.378]
  size: [0.694, 0.653, 0.12]
  yaw: 2.868
- shape: cylinder
  center: [8.925, 18.875]
  radius: 0.25
  height: 0.8
- shape: box
  center: [12.3, 19.262]
  size: [0.336, 0.448, 0.9]
  yaw: 1.904
- shape: box
  center: [19.05, 1.46]
  size: [0.617, 0.378, 0.9]
  yaw: 0.196
- shape: box
  center: [22.425, 2.333]
  size: [0.353, 0.39, 0.12]
  yaw: 1.185
- shape: box
  center: [25.8, 1.722]
  size: [0.613, 0.331, 0.04]
  yaw: 2.926
- shape: cylinder
  center: [19.05, 9.678]
  radius: 0.25
  height: 0.8
- shape: cylinder
  center: [22.425, 9.441]
  radius: 0.25
  height: 0.8
- shape: box
  center: [25.8, 10.17]
  size: [0.407, 0.368, 0.04]
  yaw: 2.408
- shape: box
  center: [19.05, 18.811]
  size: [0.62, 0.388, 0.9]
  yaw: 2.272
- shape: box
  center: [22.425, 17.613]
  size: [0.372, 0.613, 0.04]
  yaw: 1.697
- shape: box
  center: [25.8, 18.71]
  size: [0.537, 0.554, 0.04]
  yaw: 1.014
- shape: box
  center: [0.626, 4.05]
  size: [0.451, 0.322, 0.06]
  yaw: 0.395
- shape: cylinder
  center: [2.228, 6.175]
  radius: 0.25
  height: 0.8
- shape: box
  center: [2.024, 8.3]
  size: [0.542, 0.529, 0.08]
  yaw: 2.497
- shape: box
  center: [1.722, 12.55]
  size: [0.504, 0.523, 0.9]
  yaw: 1.787
- shape: box
  center: [1.802, 14.675]
  size: [0.463, 0.562, 0.04]
  yaw: 1.523
- shape: box
  center: [1.947, 16.8]
  size: [0.577, 0.316, 0.12]
  yaw: 2.457
- shape: cylinder
  center: [14.696, 4.05]
  radius: 0.25
  height: 0.8
- shape: box
  center: [15.419, 6.175]
  size: [0.638, 0.5, 0.06]
  yaw: 0.406
- shape: box
  center: [15.61, 8.3]
  size: [0.425, 0.387, 0.9]
  yaw: 2.409
- shape: cylinder
  center: [15.029, 12.55]
  radius: 0.25
  height: 0.8
- shape: box
  center: [14.452, 14.675]
  size: [0.387, 0.533, 0.06]
  yaw: 1.756
- shape: box
  center: [15.031, 16.8]
  size: [0.436, 0.457, 0.04]
  yaw: 1.572
- shape: box
  center: [28.617, 4.05]
  size: [0.586, 0.698, 0.04]
  yaw: 2.352
- shape: box
  center: [28.483, 6.175]
  size: [0.691, 0.35, 0.9]
  yaw: 2.993
- shape: box
  center: [28.47, 8.3]
  size: [0.64, 0.544, 0.08]
  yaw: 2.581
- shape: box
  center: [28.264, 12.55]
  size: [0.521, 0.56, 0.9]
  yaw: 0.742
- shape: cylinder
  center: [27.88, 14.675]
  radius: 0.25
  height: 0.8
- shape: cylinder
  center: [27.84, 16.8]
  radius: 0.25
  height: 0.8
graph:
  vertices:
    x0y0: [1.5, 1.5]
    x0y1: [1.5, 10.0]
    x0y2: [1.5, 18.5]
    x1y0: [15.0, 1.5]
    x1y1: [15.0, 10.0]
    x1y2: [15.0, 18.5]
    x2y0: [28.5, 1.5]
    x2y1: [28.5, 10.0]
    x2y2: [28.5, 18.5]
  edges:
  - [x0y0, x1y0]
  - [x0y1, x1y1]
  - [x0y2, x1y2]
  - [x1y0, x2y0]
  - [x1y1, x2y1]
  - [x1y2, x2y2]
  - [x0y0, x0y1]
  - [x0y1, x0y2]
  - [x1y0, x1y1]
  - [x1y1, x1y2]
  - [x2y0, x2y1]
  - [x2y1, x2y2]
start:
  position: [1.5, 1.5]
  yaw: 0.0
goal:
  position: [28.5, 18.5]
