# A small tasking mission for the MAVLink CLI test: two fixed-wing UAVs, three requests (plans in seconds).
kind: tasking
name: Two fixed-wing UAVs, three requests
seed: 1
world: {x_min_m: 0.0, x_max_m: 3000.0, y_min_m: 0.0, y_max_m: 3000.0, z_min_m: 0.0, z_max_m: 500.0}
agent_types:
  FAST: {nom_vel_m_s: 20.0, fuel_per_m: 0.004, avail_s: 0.0}
task_types: {SURVEY: {}}
compatibility: {FAST: [SURVEY]}
agents:
  - {id: 1, type: FAST, x_m: 300.0, y_m: 300.0, z_m: 150.0}
  - {id: 2, type: FAST, x_m: 2700.0, y_m: 300.0, z_m: 160.0}
requests:
  - {id: 1, x_m: 1000.0, y_m: 1500.0, earliest_first_visit_s: 60.0, latest_first_visit_s: 400.0, min_duration_s: 60.0}
  - {id: 2, x_m: 2200.0, y_m: 1800.0, earliest_first_visit_s: 60.0, latest_first_visit_s: 400.0, min_duration_s: 60.0}
  - {id: 3, x_m: 1600.0, y_m: 2600.0, earliest_first_visit_s: 200.0, latest_first_visit_s: 700.0, min_duration_s: 40.0}
mission: {travel: dubins, objective: requests_first, max_depth: 5}
