# Distributed air-net coverage (seed Part V): six fixed-wing air-net UAVs, 10 m/s, 6 deg/s, cover the
# square [0, 1000] m x [0, 1000] m with communication disks of Rc = 380 m, links of 380 m. They start
# close together near the centre (the Matlab excerpt's rand(6,2)*0.5 - 0.25, scaled: a 250 m box).
kind: coverage
name: seed example, start near the centre
mode: fixed_wing
area_m: [[0, 0], [1000, 0], [1000, 1000], [0, 1000]]
n_uavs: 6
start: {width_m: 250, heading: outward}
speed_m_s: 10
turn_rate_max_deg_s: 6
coverage_radius_m: 380
comms:
  range_m: 380
horizon_s: 600
seed: 0
