# Distributed target search: the seed's example (Part IV 4.3.1).
kind: search
name: seed example, 2 km square, 3 UAVs from a corner, 5 static targets
seed: 0
region:
  outer: [[0, 0], [2000, 0], [2000, 2000], [0, 2000]]
  cell_m: 25
targets:
  count: 5
  motion: static
uavs:
  count: 3
  altitude_m: 120
  airspeed_m_s: 16.4
  camera: {footprint_m: 150}
comms:
  range_m: 3000
sensing:
  pd: 0.9
  pf: 0.1
  look_model: period
  sensor_period_s: 0.5
  p_declare: 0.9
  p_clear: 0.1
planning:
  planner: sweep
  fusion: increments
duration_s: 1800
