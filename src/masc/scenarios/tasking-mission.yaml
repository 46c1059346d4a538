# A tasking mission with the seed's full request model (Part III, 3.1.1-3.1.8): requests needing 1-3 UAVs
# together, first-visit windows, minimum visit durations and revisit chains; two fixed-wing UAV types flying
# Dubins paths (turn radius v / 7.1 deg/s); obstacles blocking line of sight; the CSG as a relay node with the
# rule "some UAV linked to the CSG in every 900 s window"; 10 % packet loss; a UAV lost mid-mission and a
# request added later (replanning from the current state).
kind: tasking
name: Mission with coupled requests, revisits, obstacles, CSG and replanning
seed: 3
world: {x_min_m: 0.0, x_max_m: 6000.0, y_min_m: 0.0, y_max_m: 6000.0, z_min_m: 0.0, z_max_m: 500.0}
agent_types:
  FAST: {nom_vel_m_s: 25.0, fuel_per_m: 0.004, avail_s: 0.0}
  SLOW: {nom_vel_m_s: 15.0, fuel_per_m: 0.002, avail_s: 0.0}
task_types: {SURVEY: {}}
compatibility: {FAST: [SURVEY], SLOW: [SURVEY]}
agents:
  - {id: 1, type: FAST, x_m: 500.0, y_m: 600.0, z_m: 200.0}
  - {id: 2, type: FAST, x_m: 5400.0, y_m: 700.0, z_m: 200.0}
  - {id: 3, type: FAST, x_m: 5200.0, y_m: 5300.0, z_m: 200.0}
  - {id: 4, type: FAST, x_m: 800.0, y_m: 5100.0, z_m: 200.0}
  - {id: 5, type: SLOW, x_m: 3000.0, y_m: 1200.0, z_m: 180.0}
  - {id: 6, type: SLOW, x_m: 4800.0, y_m: 3000.0, z_m: 180.0}
  - {id: 7, type: SLOW, x_m: 3000.0, y_m: 4800.0, z_m: 180.0}
  - {id: 8, type: SLOW, x_m: 1200.0, y_m: 3000.0, z_m: 180.0}
requests:
  - {id: 1, x_m: 1500.0, y_m: 1400.0, uavs_required: 2, earliest_first_visit_s: 200.0, latest_first_visit_s: 900.0, min_duration_s: 120.0}
  - {id: 2, x_m: 4600.0, y_m: 1500.0, earliest_first_visit_s: 100.0, latest_first_visit_s: 600.0, min_duration_s: 90.0}
  - {id: 3, x_m: 4300.0, y_m: 4500.0, uavs_required: 3, earliest_first_visit_s: 600.0, latest_first_visit_s: 1400.0, min_duration_s: 150.0}
  - {id: 4, x_m: 1400.0, y_m: 4500.0, earliest_first_visit_s: 0.0, latest_first_visit_s: 600.0, min_duration_s: 60.0, max_interval_s: 600.0, revisit_until_s: 2400.0}
  - {id: 5, x_m: 2500.0, y_m: 2200.0, earliest_first_visit_s: 300.0, latest_first_visit_s: 1200.0, min_duration_s: 100.0, uav_types: [SLOW]}
  - {id: 6, x_m: 5200.0, y_m: 2600.0, uavs_required: 2, earliest_first_visit_s: 900.0, latest_first_visit_s: 1800.0, min_duration_s: 120.0}
  - {id: 7, x_m: 900.0, y_m: 2500.0, earliest_first_visit_s: 1200.0, latest_first_visit_s: 2000.0, min_duration_s: 90.0, heading_deg: 90.0}
  - {id: 8, x_m: 3600.0, y_m: 5400.0, earliest_first_visit_s: 400.0, latest_first_visit_s: 1000.0, min_duration_s: 80.0, max_interval_s: 700.0, revisit_until_s: 2600.0}
  - {id: 9, x_m: 5600.0, y_m: 5600.0, uavs_required: 2, earliest_first_visit_s: 0.0, latest_first_visit_s: 150.0, min_duration_s: 120.0}
  - {id: 10, x_m: 300.0, y_m: 300.0, uavs_required: 3, earliest_first_visit_s: 0.0, latest_first_visit_s: 200.0, min_duration_s: 300.0, uav_types: [FAST]}
  - {id: 11, x_m: 3200.0, y_m: 3900.0, earliest_first_visit_s: 1500.0, latest_first_visit_s: 2400.0, min_duration_s: 120.0}
  - {id: 12, x_m: 2000.0, y_m: 5600.0, uavs_required: 2, earliest_first_visit_s: 1800.0, latest_first_visit_s: 2600.0, min_duration_s: 100.0}
obstacles:
  - {name: ridge, polygon_m: [[2000.0, 3300.0], [2600.0, 3300.0], [2600.0, 4300.0], [2000.0, 4300.0]], height_m: 400.0}
  - {name: hill, polygon_m: [[3800.0, 2000.0], [4400.0, 2000.0], [4400.0, 2500.0], [3800.0, 2500.0]], height_m: 300.0}
  - {name: tower block, polygon_m: [[1600.0, 1900.0], [1900.0, 1900.0], [1900.0, 2200.0], [1600.0, 2200.0]], height_m: 250.0}
csg: {x_m: 3000.0, y_m: 3000.0, z_m: 10.0, range_m: 1500.0, window_s: 900.0, min_link_s: 30.0, relay_altitude_m: 200.0}
links: {range_m: 3500.0, line_of_sight: true, csg_relays: true}
network: {loss_prob: 0.1}
mission: {travel: dubins, objective: requests_first, max_depth: 10}
replan_events:
  - t_s: 900.0
    lose_uavs: [3]
  - t_s: 1300.0
    add_requests:
      - {id: 13, x_m: 4000.0, y_m: 800.0, uavs_required: 2, earliest_first_visit_s: 1500.0, latest_first_visit_s: 2400.0, min_duration_s: 100.0}
