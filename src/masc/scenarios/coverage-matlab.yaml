# The seed's Matlab excerpt: single integrators in [-1, 1]^2, UAVposition = rand(6,2)*0.5 - 0.25,
# sensing (coverage) radius Rs = 0.6, communication radius Rc = 1, 500 steps of VR = 0.1, cells of 0.02.
kind: coverage
name: Matlab excerpt
mode: matlab
area_m: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
n_uavs: 6
start: {centre_m: [0, 0], width_m: 0.5, heading: north}
speed_m_s: 0.1
coverage_radius_m: 0.6
comms:
  range_m: 1.0
link_margin_m: 0.0
horizon_s: 500
dt_s: 1.0
grid_cell_m: 0.02
seed: 0
