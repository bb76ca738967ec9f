# Laid out by scripts/make_worlds.py.
version: 1
name: cluttered
description: 'A grid of 3 m halls densely strewn with low obstacles across their width (paper Fig. 9): thin bars to step over, low platforms to step onto, and a few tall boxes to walk round.'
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
  center: [5.507, 0.55]
  size: [0.781, 0.8, 0.107]
  yaw: 0.065
- shape: box
  center: [5.633, 1.5]
  size: [0.858, 0.8, 0.115]
  yaw: -0.142
- shape: box
  center: [5.537, 2.45]
  size: [0.745, 0.8, 0.064]
  yaw: -0.148
- shape: box
  center: [8.925, 0.45]
  size: [0.6, 0.6, 0.9]
  yaw: 0.0
- shape: box
  center: [8.425, 2.075]
  size: [0.06, 1.55, 0.08]
  yaw: 0.0
- shape: box
  center: [9.425, 2.075]
  size: [0.5, 1.55, 0.1]
  yaw: 0.193
- shape: box
  center: [12.263, 0.55]
  size: [0.812, 0.8, 0.078]
  yaw: 0.072
- shape: box
  center: [12.256, 1.5]
  size: [0.835, 0.8, 0.119]
  yaw: 0.146
- shape: box
  center: [12.377, 2.45]
  size: [0.874, 0.8, 0.102]
  yaw: 0.016
- shape: box
  center: [5.55, 8.95]
  size: [0.6, 0.6, 0.9]
  yaw: 0.0
- shape: box
  center: [5.05, 10.575]
  size: [0.06, 1.55, 0.08]
  yaw: 0.0
- shape: box
  center: [6.05, 10.575]
  size: [0.5, 1.55, 0.1]
  yaw: -0.164
- shape: box
  center: [8.946, 9.05]
  size: [0.743, 0.8, 0.108]
  yaw: -0.091
- shape: box
  center: [8.837, 10.0]
  size: [0.638, 0.8, 0.118]
  yaw: -0.11
- shape: box
  center: [8.87, 10.95]
  size: [0.713, 0.8, 0.097]
  yaw: 0.085
- shape: box
  center: [12.216, 9.05]
  size: [0.879, 0.8, 0.106]
  yaw: -0.054
- shape: box
  center: [12.238, 10.0]
  size: [0.779, 0.8, 0.096]
  yaw: -0.07
- shape: box
  center: [12.234, 10.95]
  size: [0.83, 0.8, 0.1]
  yaw: 0.09
- shape: box
  center: [5.55, 17.45]
  size: [0.6, 0.6, 0.9]
  yaw: 0.0
- shape: box
  center: [5.05, 19.075]
  size: [0.06, 1.55, 0.08]
  yaw: 0.0
- shape: box
  center: [6.05, 19.075]
  size: [0.5, 1.55, 0.1]
  yaw: -0.17
- shape: box
  center: [8.925, 18.5]
  size: [0.06, 2.7, 0.05]
  yaw: -0.064
- shape: box
  center: [12.308, 17.55]
  size: [0.785, 0.8, 0.096]
  yaw: 0.041
- shape: box
  center: [12.265, 18.5]
  size: [0.816, 0.8, 0.061]
  yaw: -0.037
- shape: box
  center: [12.211, 19.45]
  size: [0.638, 0.8, 0.114]
  yaw: 0.031
- shape: box
  center: [19.05, 0.45]
  size: [0.6, 0.6, 0.9]
  yaw: 0.0
- shape: box
  center: [18.55, 2.075]
  size: [0.06, 1.55, 0.08]
  yaw: 0.0
- shape: box
  center: [19.55, 2.075]
  size: [0.5, 1.55, 0.1]
  yaw: 0.042
- shape: box
  center: [22.425, 0.45]
  size: [0.6, 0.6, 0.9]
  yaw: 0.0
- shape: box
  center: [21.925, 2.075]
  size: [0.06, 1.55, 0.08]
  yaw: 0.0
- shape: box
  center: [22.925, 2.075]
  size: [0.5, 1.55, 0.1]
  yaw: 0.049
- shape: box
  center: [25.802, 0.55]
  size: [0.767, 0.8, 0.094]
  yaw: -0.047
- shape: box
  center: [25.834, 1.5]
  size: [0.722, 0.8, 0.099]
  yaw: -0.005
- shape: box
  center: [25.85, 2.45]
  size: [0.808, 0.8, 0.062]
  yaw: 0.085
- shape: box
  center: [19.05, 11.05]
  size: [0.6, 0.6, 0.9]
  yaw: 0.0
- shape: box
  center: [18.55, 9.425]
  size: [0.06, 1.55, 0.08]
  yaw: 0.0
- shape: box
  center: [19.55, 9.425]
  size: [0.5, 1.55, 0.1]
  yaw: 0.093
- shape: box
  center: [22.425, 8.95]
  size: [0.6, 0.6, 0.9]
  yaw: 0.0
- shape: box
  center: [21.925, 10.575]
  size: [0.06, 1.55, 0.08]
  yaw: 0.0
- shape: box
  center: [22.925, 10.575]
  size: [0.5, 1.55, 0.1]
  yaw: -0.0
- shape: box
  center: [25.8, 8.95]
  size: [0.6, 0.6, 0.9]
  yaw: 0.0
- shape: box
  center: [25.3, 10.575]
  size: [0.06, 1.55, 0.08]
  yaw: 0.0
- shape: box
  center: [26.3, 10.575]
  size: [0.5, 1.55, 0.1]
  yaw: 0.135
- shape: box
  center: [19.05, 18.5]
  size: [0.06, 2.7, 0.066]
  yaw: -0.056
- shape: box
  center: [22.428, 17.55]
  size: [0.605, 0.8, 0.072]
  yaw: -0.085
- shape: box
  center: [22.441, 18.5]
  size: [0.768, 0.8, 0.091]
  yaw: -0.048
- shape: box
  center: [22.403, 19.45]
  size: [0.75, 0.8, 0.094]
  yaw: 0.02
- shape: box
  center: [25.8, 17.45]
  size: [0.6, 0.6, 0.9]
  yaw: 0.0
- shape: box
  center: [25.3, 19.075]
  size: [0.06, 1.55, 0.08]
  yaw: 0.0
- shape: box
  center: [26.3, 19.075]
  size: [0.5, 1.55, 0.1]
  yaw: 0.198
- shape: box
  center: [2.55, 4.05]
  size: [0.6, 0.6, 0.9]
  yaw: 0.0
- shape: box
  center: [0.925, 3.55]
  size: [1.55, 0.06, 0.08]
  yaw: 0.0
- shape: box
  center: [0.925, 4.55]
  size: [1.55, 0.5, 0.1]
  yaw: 0.191
- shape: box
  center: [2.55, 6.175]
  size: [0.6, 0.6, 0.9]
  yaw: 0.0
- shape: box
  center: [0.925, 5.675]
  size: [1.55, 0.06, 0.08]
  yaw: 0.0
- shape: box
  center: [0.925, 6.675]
  size: [1.55, 0.5, 0.1]
  yaw: 0.181
- shape: box
  center: [1.5, 8.3]
  size: [2.7, 0.06, 0.074]
  yaw: 0.07
- shape: box
  center: [0.55, 12.572]
  size: [0.8, 0.846, 0.082]
  yaw: 0.016
- shape: box
  center: [1.5, 12.58]
  size: [0.8, 0.671, 0.106]
  yaw: -0.103
- shape: box
  center: [2.45, 12.477]
  size: [0.8, 0.681, 0.109]
  yaw: -0.007
- shape: box
  center: [2.55, 14.675]
  size: [0.6, 0.6, 0.9]
  yaw: 0.0
- shape: box
  center: [0.925, 14.175]
  size: [1.55, 0.06, 0.08]
  yaw: 0.0
- shape: box
  center: [0.925, 15.175]
  size: [1.55, 0.5, 0.1]
  yaw: 0.025
- shape: box
  center: [1.5, 16.8]
  size: [2.7, 0.06, 0.053]
  yaw: -0.037
- shape: box
  center: [14.05, 4.088]
  size: [0.8, 0.644, 0.082]
  yaw: -0.015
- shape: box
  center: [15.0, 4.13]
  size: [0.8, 0.721, 0.068]
  yaw: -0.024
- shape: box
  center: [15.95, 4.024]
  size: [0.8, 0.77, 0.067]
  yaw: -0.023
- shape: box
  center: [15.0, 6.175]
  size: [2.7, 0.06, 0.083]
  yaw: -0.018
- shape: box
  center: [15.0, 8.3]
  size: [2.7, 0.06, 0.068]
  yaw: 0.075
- shape: box
  center: [16.05, 12.55]
  size: [0.6, 0.6, 0.9]
  yaw: 0.0
- shape: box
  center: [14.425, 12.05]
  size: [1.55, 0.06, 0.08]
  yaw: 0.0
- shape: box
  center: [14.425, 13.05]
  size: [1.55, 0.5, 0.1]
  yaw: -0.04
- shape: box
  center: [15.0, 14.675]
  size: [2.7, 0.06, 0.077]
  yaw: 0.086
- shape: box
  center: [13.95, 16.8]
  size: [0.6, 0.6, 0.9]
  yaw: 0.0
- shape: box
  center: [15.575, 16.3]
  size: [1.55, 0.06, 0.08]
  yaw: 0.0
- shape: box
  center: [15.575, 17.3]
  size: [1.55, 0.5, 0.1]
  yaw: -0.086
- shape: box
  center: [27.45, 4.05]
  size: [0.6, 0.6, 0.9]
  yaw: 0.0
- shape: box
  center: [29.075, 3.55]
  size: [1.55, 0.06, 0.08]
  yaw: 0.0
- shape: box
  center: [29.075, 4.55]
  size: [1.55, 0.5, 0.1]
  yaw: 0.117
- shape: box
  center: [28.5, 6.175]
  size: [2.7, 0.06, 0.056]
  yaw: 0.081
- shape: box
  center: [29.55, 8.3]
  size: [0.6, 0.6, 0.9]
  yaw: 0.0
- shape: box
  center: [27.925, 7.8]
  size: [1.55, 0.06, 0.08]
  yaw: 0.0
- shape: box
  center: [27.925, 8.8]
  size: [1.55, 0.5, 0.1]
  yaw: -0.094
- shape: box
  center: [27.55, 12.61]
  size: [0.8, 0.677, 0.067]
  yaw: 0.029
- shape: box
  center: [28.5, 12.633]
  size: [0.8, 0.694, 0.091]
  yaw: -0.033
- shape: box
  center: [29.45, 12.638]
  size: [0.8, 0.859, 0.089]
  yaw: 0.144
- shape: box
  center: [27.55, 14.659]
  size: [0.8, 0.769, 0.106]
  yaw: 0.061
- shape: box
  center: [28.5, 14.659]
  size: [0.8, 0.882, 0.119]
  yaw: 0.105
- shape: box
  center: [29.45, 14.666]
  size: [0.8, 0.846, 0.076]
  yaw: -0.098
- shape: box
  center: [28.5, 16.8]
  size: [2.7, 0.06, 0.054]
  yaw: 0.06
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
