# The paper's windows map 1-3-1 (Novosad et al., RA-L 2023), rebuilt from the
# geometry of the authors' meshes: walls 1.5 m thick spanning the whole volume,
# windows as rectangular holes. Gates A, B, C are the windows of the first,
# second and third wall, numbered by increasing x.
name: windows-1-3-1
space: planar
plane_height: 3.5
bounds: {min: [-11.13, -15.6, 0.04], max: [15.91, 11.11, 8.12]}
robot_radius: 0.3
resolution: 0.1
classes: ["A1 B2 C1", "A1 B1 C1", "A1 B3 C1"]  # by the length of each class's shortest path: pi_1 first
settings: {samples: 500, neighbours: 13, ellipse_ratio: 3.0, min_clusters: 5, max_clusters: 9, kappa_p: 1.8, kappa_s: 1.5}
obstacles:
  - {type: box, min: [-11.13, -15.6, 0.04], max: [15.91, 11.11, 0.114]}  # ground
  - type: wall
    axis: y
    thickness: [-10.01, -8.5]
    x: [-11.13, 15.91]
    z: [0.04, 8.12]
    holes:
      - {gate: A1, x: [0.27, 3.23], z: [2.32, 5.28]}
  - type: wall
    axis: y
    thickness: [-3.37, -1.87]
    x: [-11.13, 15.91]
    z: [0.04, 8.12]
    holes:
      - {gate: B1, x: [-7.85, -4.89], z: [2.32, 5.28]}
      - {gate: B2, x: [1.57, 4.09], z: [2.56, 5.06]}
      - {gate: B3, x: [10.21, 12.41], z: [2.7, 4.92]}
  - type: wall
    axis: y
    thickness: [3.48, 4.99]
    x: [-11.13, 15.91]
    z: [0.04, 8.12]
    holes:
      - {gate: C1, x: [0.27, 3.23], z: [2.32, 5.28]}
queries:
  - {name: default, start: [-6, -13], goal: [8, 9]}
