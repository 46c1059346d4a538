# The seed's Example 1 (Part III, 3.1.6): the tethered UAVs' self-assignment. Three UAVs tethered near one
# ground station self-deploy one UAV to each of three specified locations (MAX_DEPTH 1: a tethered UAV
# holds one station). CBBA finds the assignment by local bids and consensus, without a central planner.
kind: tasking
name: Tethered UAVs self-assignment (3 UAVs, 3 locations)
seed: 0
world: {x_min_m: -2.0, x_max_m: 2.5, y_min_m: -1.5, y_max_m: 5.5, z_min_m: 0.0, z_max_m: 2.0}
agent_types:
  TETHERED_UAV: {nom_vel_m_s: 1.0, fuel_per_m: 1.0, avail_s: 0.0}
task_types:
  STATION: {value: 100.0, start_s: 0.0, end_s: 1000.0, duration_s: 600.0, lambda_per_s: 0.05}
compatibility:
  TETHERED_UAV: [STATION]
max_depth: 1
agents:
  - {id: 1, type: TETHERED_UAV, x_m: -0.4, y_m: 0.0, z_m: 0.0}
  - {id: 2, type: TETHERED_UAV, x_m: 0.0, y_m: 0.0, z_m: 0.0}
  - {id: 3, type: TETHERED_UAV, x_m: 0.4, y_m: 0.0, z_m: 0.0}
tasks:
  - {id: 1, type: STATION, x_m: -1.5, y_m: 3.5, z_m: 1.5}
  - {id: 2, type: STATION, x_m: 0.2, y_m: 4.8, z_m: 1.5}
  - {id: 3, type: STATION, x_m: 2.0, y_m: 3.0, z_m: 1.5}
network: {graph: line}
