# The paper's building: two storeys with doors, windows and floor openings,
# planned in 3D (Novosad et al., RA-L 2023). Each slab is a wall or floor
# with rectangular holes.
name: building
space: 3d
bounds: {min: [-15, -20, -0.05], max: [15, 20, 6.25]}
robot_radius: 0.2
resolution: 0.2
settings: {samples: 1000, neighbours: 13, ellipse_ratio: 3.0, min_clusters: 5, max_clusters: 20, kappa_s: 1.5}
obstacles:
  - {type: box, min: [-15, -20, -0.05], max: [15, 20, 0]}      # the ground plane at z = 0
  - {type: box, min: [-15, 19.95, 0], max: [15, 20, 6.2]}      # the back plane at y = 20
  - type: wall
    axis: z
    thickness: [2.80, 3.20]
    x: [-10.00, 10.00]
    y: [-14.90, 14.90]
    holes:
      - {x: [-5.65, -3.25], y: [3.80, 6.20]}
      - {x: [-1.20, 1.20], y: [-14.55, -12.15]}
  - type: wall
    axis: y
    thickness: [-4.19, -3.79]
    x: [2.80, 10.00]
    z: [-0.05, 6.05]
    holes:
      - {x: [3.15, 5.55], z: [0.00, 2.50]}
  - type: wall
    axis: y
    thickness: [-4.19, -3.79]
    x: [-10.00, -2.80]
    z: [-0.05, 6.05]
    holes:
      - {x: [-5.90, -3.50], z: [0.00, 2.50]}
  - type: wall
    axis: x
    thickness: [-10.20, -9.80]
    y: [-15.00, 15.00]
    z: [-0.05, 6.25]
    holes:
      - {y: [-11.60, -10.40], z: [4.15, 5.35]}
      - {y: [-6.20, -5.00], z: [4.15, 5.35]}
      - {y: [-0.80, 0.40], z: [4.15, 5.35]}
      - {y: [4.60, 5.80], z: [4.15, 5.35]}
      - {y: [5.80, 8.20], z: [0.00, 2.60]}
      - {y: [10.00, 11.20], z: [4.15, 5.35]}
  - type: wall
    axis: y
    thickness: [14.60, 15.00]
    x: [-10.00, 10.00]
    z: [-0.05, 6.25]
    holes:
      - {x: [-1.20, 1.20], z: [0.00, 2.60]}
  - type: wall
    axis: z
    thickness: [5.80, 6.20]
    x: [-10.00, 10.00]
    y: [-14.90, 14.90]
  - type: wall
    axis: x
    thickness: [-3.20, -2.80]
    y: [-15.00, 15.00]
    z: [-0.05, 6.05]
    holes:
      - {y: [-6.90, -4.50], z: [3.00, 5.50]}
      - {y: [-3.70, -1.30], z: [3.00, 5.50]}
      - {y: [0.80, 3.20], z: [0.00, 2.50]}
      - {y: [8.50, 10.90], z: [3.00, 5.50]}
      - {y: [10.75, 13.15], z: [0.00, 2.50]}
  - type: wall
    axis: y
    thickness: [-15.00, -14.60]
    x: [-10.00, 10.00]
    z: [-0.05, 6.25]
    holes:
      - {x: [-9.50, -7.10], z: [0.00, 2.60]}
      - {x: [-6.60, -5.40], z: [4.15, 5.35]}
      - {x: [-0.60, 0.60], z: [4.15, 5.35]}
      - {x: [5.40, 6.60], z: [4.15, 5.35]}
      - {x: [7.25, 9.65], z: [0.00, 2.60]}
  - type: wall
    axis: x
    thickness: [9.80, 10.20]
    y: [-15.00, 15.00]
    z: [-0.05, 6.25]
    holes:
      - {y: [-11.60, -10.40], z: [4.15, 5.35]}
      - {y: [-6.20, -5.00], z: [4.15, 5.35]}
      - {y: [-0.80, 0.40], z: [4.15, 5.35]}
      - {y: [4.60, 5.80], z: [4.15, 5.35]}
      - {y: [10.00, 11.20], z: [4.15, 5.35]}
  - type: wall
    axis: x
    thickness: [2.80, 3.20]
    y: [-15.00, 15.00]
    z: [-0.05, 6.05]
    holes:
      - {y: [-14.25, -11.85], z: [3.00, 5.50]}
      - {y: [-3.60, -1.20], z: [0.00, 2.50]}
      - {y: [0.85, 3.25], z: [3.00, 5.50]}
      - {y: [4.40, 6.80], z: [0.00, 2.50]}
      - {y: [12.25, 14.65], z: [3.00, 5.50]}
  - type: wall
    axis: y
    thickness: [3.35, 3.75]
    x: [2.80, 10.00]
    z: [-0.05, 6.05]
    holes:
      - {x: [7.25, 9.65], z: [3.00, 5.50]}
  - type: wall
    axis: y
    thickness: [3.35, 3.75]
    x: [-10.00, -2.80]
    z: [-0.05, 6.05]
    holes:
      - {x: [-9.70, -7.30], z: [3.00, 5.50]}
queries:
  - {name: building, start: [-13, 0, 1], goal: [13, 0, 1], settings: {kappa_p: 2.0}}
  - {name: building1, start: [-8, 13, 4.2], goal: [8, -13, 4.2], settings: {kappa_p: 2.0}}
  - {name: building2, start: [0, -13, 1], goal: [0, 13, 4.2], settings: {kappa_p: 2.5}}
