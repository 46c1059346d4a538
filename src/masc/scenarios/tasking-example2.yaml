# The seed's Example 2 (Part III, 3.1.7): tasks with time windows, heterogeneous agent-task compatibility and
# scores that balance task reward against fuel. A1-A2 are agents of type 1, A3-A5 of type 2; T1-T3 are tasks
# of type 1, T4-T7 of type 2. Type-1 agents service type-1 tasks, type-2 agents type-2 tasks.
kind: tasking
name: Example 2 (2 agent types, 2 task types, windows, compatibility, fuel)
seed: 0
world: {x_min_m: -2.0, x_max_m: 2.5, y_min_m: -1.5, y_max_m: 5.5, z_min_m: 0.0, z_max_m: 2.0}
agent_types:
  TYPE1: {nom_vel_m_s: 2.0, fuel_per_m: 1.0}
  TYPE2: {nom_vel_m_s: 1.5, fuel_per_m: 2.0}
task_types:
  TYPE1: {value: 100.0, start_s: 0.0, end_s: 200.0, duration_s: 200.0, lambda_per_s: 0.1}
  TYPE2: {value: 150.0, start_s: 0.0, end_s: 600.0, duration_s: 300.0, lambda_per_s: 0.05}
compatibility:
  TYPE1: [TYPE1]
  TYPE2: [TYPE2]
max_depth: 3
agents:
  - {id: 1, type: TYPE1, x_m: -1.5, y_m: -1.0, z_m: 0.0}
  - {id: 2, type: TYPE1, x_m: 2.0, y_m: 5.0, z_m: 0.0, fuel_per_m: 1.5}
  - {id: 3, type: TYPE2, x_m: -1.8, y_m: 5.2, z_m: 0.0}
  - {id: 4, type: TYPE2, x_m: 0.3, y_m: 1.8, z_m: 0.0, avail_s: 50.0}
  - {id: 5, type: TYPE2, x_m: 2.2, y_m: -1.2, z_m: 0.0, fuel_per_m: 3.0}
tasks:
  - {id: 1, type: TYPE1, x_m: -1.0, y_m: 0.5, z_m: 1.0, start_s: 0.0, end_s: 150.0}
  - {id: 2, type: TYPE1, x_m: 0.5, y_m: 1.0, z_m: 1.5, start_s: 250.0, end_s: 450.0}
  - {id: 3, type: TYPE1, x_m: 1.5, y_m: 4.0, z_m: 0.5, start_s: 100.0, end_s: 300.0}
  - {id: 4, type: TYPE2, x_m: -1.2, y_m: 3.5, z_m: 0.0, start_s: 0.0, end_s: 400.0}
  - {id: 5, type: TYPE2, x_m: 0.8, y_m: 3.0, z_m: 0.0, start_s: 100.0, end_s: 500.0}
  - {id: 6, type: TYPE2, x_m: -0.5, y_m: 4.8, z_m: 0.0, start_s: 700.0, end_s: 1100.0}
  - {id: 7, type: TYPE2, x_m: 1.8, y_m: 0.0, z_m: 0.0, start_s: 400.0, end_s: 900.0, value: 200.0}
network: {graph: range, range_m: 4.5}
