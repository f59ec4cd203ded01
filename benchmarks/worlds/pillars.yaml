# A world outside the paper, for the stage benchmarks: a sphere flying in
# 3D through pillars of several heights, over the low ones and between the
# tall ones, so most checks meet a cylinder's top or bottom, where the
# analytic back end has no closed form.
name: pillars
space: 3d
bounds: {min: [-5, -5, 0], max: [5, 5, 4]}
robot_radius: 0.25
resolution: 0.2
settings: {samples: 1000, neighbours: 13, ellipse_ratio: 1.6, min_clusters: 5, max_clusters: 15, kappa_s: 1.3}
obstacles:
  - {type: box, min: [-5, -5, -0.1], max: [5, 5, 0]}  # the ground
  - {type: cylinder, center: [-2.5, -1.5], radius: 0.4, z: [0, 1.2]}
  - {type: cylinder, center: [-2.5, 0.5], radius: 0.3, z: [0, 3.0]}
  - {type: cylinder, center: [-2.5, 2.5], radius: 0.4, z: [0, 1.8]}
  - {type: cylinder, center: [-1.0, -2.5], radius: 0.3, z: [0, 2.4]}
  - {type: cylinder, center: [-1.0, -0.5], radius: 0.4, z: [0, 1.5]}
  - {type: cylinder, center: [-1.0, 1.5], radius: 0.3, z: [0.8, 4.0]}
  - {type: cylinder, center: [0.5, -1.5], radius: 0.4, z: [0, 3.5]}
  - {type: cylinder, center: [0.5, 0.5], radius: 0.3, z: [0, 1.0]}
  - {type: cylinder, center: [0.5, 2.5], radius: 0.4, z: [0, 2.2]}
  - {type: cylinder, center: [2.0, -0.5], radius: 0.3, z: [0, 1.6]}
  - {type: cylinder, center: [2.0, 1.5], radius: 0.4, z: [1.2, 4.0]}
  - {type: cylinder, center: [3.0, -2.0], radius: 0.3, z: [0, 2.8]}
queries:
  - {name: default, start: [-4.3, 0, 1.6], goal: [4.3, 0, 1.6], settings: {kappa_p: 1.6}}
