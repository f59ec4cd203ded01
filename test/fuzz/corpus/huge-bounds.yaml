name: big
space: planar
plane_height: 1
bounds: {min: [-1e308, -5, 0], max: [1e308, 5, 2]}
robot_radius: 0.3
obstacles: []
queries:
  - {name: q, start: [0, 3.5], goal: [0, -3.5]}
