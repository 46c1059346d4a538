# A hilly map for the USARSim simulator: 130 m x 130 m of terrain (world frame: x East, y North, heights up),
# two player starts and the stock AirRobot sensors of DefaultUSAR.ini (no GroundTruth).
#   masc usarsim serve --map hills.yaml       masc usarsim mission SCHEDULES --map hills.yaml
level: MASC-Hills
start_poses:
  - {name: PlayerStart_0, location_m: [0.0, 0.0, -1.0], rotation_rad: [0.0, 0.0, 0.0]}
  - {name: PlayerStart_1, location_m: [2.0, 0.0, -1.0], rotation_rad: [0.0, 0.0, 0.0]}
terrain:
  origin_m: [-30.0, -30.0]
  cell_m: 10.0
  heights_m:
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0.47, 0.97, 0.75, 0, 0, 0, 0, 0, 0, 0.63]
    - [0, 0, 0, 0, 1.2, 2.07, 1.68, 0.23, 0, 0, 0, 0, 0, 1.47]
    - [0, 0, 0, 0, 1.47, 2.47, 2.02, 0.34, 0, 0, 0, 0, 0, 1.77]
    - [0, 0, 0, 0, 1.2, 2.07, 1.68, 0.23, 0, 0, 0, 0, 0, 1.47]
    - [0, 0, 0, 0, 0.47, 0.97, 0.75, 0, 0, 0, 0, 0, 0, 0.63]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0.78, 1.01, 0.5, 0, 0, 0, 0, 0, 0.14, 0.89, 0.97, 0.32, 0, 0]
    - [1.7, 2.09, 1.22, 0, 0, 0, 0, 0, 0.59, 1.88, 2.01, 0.91, 0, 0]
    - [2.02, 2.47, 1.46, 0, 0, 0, 0, 0, 0.75, 2.23, 2.38, 1.12, 0, 0]
    - [1.66, 2.04, 1.18, 0, 0, 0, 0, 0, 0.57, 1.84, 1.96, 0.88, 0, 0]
    - [0.71, 0.93, 0.45, 0, 0, 0, 0, 0, 0.1, 0.81, 0.88, 0.28, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0.53, 1.05, 0.82, 0, 0, 0, 0, 0, 0, 0.69]
sensors: {ground_truth: false, gps: true, imu: true, altitude: true, compass: true, mission_time: true,
          gps_satellites: 8}
