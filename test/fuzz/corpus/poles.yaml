# The paper's poles map: 15 thin vertical poles on a 10 x 10 m floor,
# planned in the plane z = 1.3 (Novosad et al., RA-L 2023).
name: poles
space: planar
plane_height: 1.3
bounds: {min: [-5, -5, 0], max: [5, 5, 2.8]}
robot_radius: 0.3
resolution: 0.2
settings: {samples: 300, neighbours: 13, ellipse_ratio: 1.25, min_clusters: 5, max_clusters: 15, kappa_s: 1.2}
obstacles:
  - {type: box, min: [-5, -5, 0], max: [5, 5, 0.1]}  # floor
  - {type: cylinder, center: [0, -0], radius: 0.1, z: [0, 2.8]}
  - {type: cylinder, center: [2.361, -0.84], radius: 0.1, z: [0, 2.8]}
  - {type: cylinder, center: [2.59, -0.59], radius: 0.1, z: [0, 2.8]}
  - {type: cylinder, center: [2.912, -0.704], radius: 0.1, z: [0, 2.8]}
  - {type: cylinder, center: [-1.354, -1.327], radius: 0.1, z: [0, 2.8]}
  - {type: cylinder, center: [-2.558, -0.603], radius: 0.1, z: [0, 2.8]}
  - {type: cylinder, center: [-2.88, -0.489], radius: 0.1, z: [0, 2.8]}
  - {type: cylinder, center: [-2.718, 1.228], radius: 0.1, z: [0, 2.8]}
  - {type: cylinder, center: [0.317, 2.684], radius: 0.1, z: [0, 2.8]}
  - {type: cylinder, center: [1.268, -1.27], radius: 0.1, z: [0, 2.8]}
  - {type: cylinder, center: [1.157, 1.355], radius: 0.1, z: [0, 2.8]}
  - {type: cylinder, center: [0.001, 2.687], radius: 0.1, z: [0, 2.8]}
  - {type: cylinder, center: [-3.109, -0.739], radius: 0.1, z: [0, 2.8]}
  - {type: cylinder, center: [0.026, -2.28], radius: 0.1, z: [0, 2.8]}
  - {type: cylinder, center: [-0.803, 1.526], radius: 0.1, z: [0, 2.8]}
queries:
  - {name: poles, start: [0, 3.5], goal: [0, -3.5], settings: {kappa_p: 2.0}}
  - {name: poles1, start: [-3.5, 0], goal: [3.5, 0], settings: {kappa_p: 1.2}}
  - {name: poles2, start: [-2.5, -2.5], goal: [2.5, 2.5], settings: {kappa_p: 1.6}}
