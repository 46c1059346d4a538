# Default tasking scenario: a seeded random instance drawn as MainTestScript.m does (N = 5 agents: QUAD, QUAD,
# CAR, CAR, CAR; M = 7 tasks: 3 TRACK, 4 RESCUE; start = U(0, 100) s, latest start = start + duration;
# MAX_DEPTH 3). Regenerate with: masc tasking random --agents 5 --tasks 7 --seed 1 -o tasking.yaml
kind: tasking
name: MainTestScript random instance (N=5, M=7, seed 1)
seed: 1
world:
  x_min_m: -2.0
  x_max_m: 2.5
  y_min_m: -1.5
  y_max_m: 5.5
  z_min_m: 0.0
  z_max_m: 2.0
agent_types:
  QUAD:
    nom_vel_m_s: 2.0
    fuel_per_m: 1.0
    avail_s: 0.0
  CAR:
    nom_vel_m_s: 2.0
    fuel_per_m: 1.0
    avail_s: 0.0
task_types:
  TRACK:
    value: 100.0
    start_s: 0.0
    end_s: 3000.0
    duration_s: 200.0
    lambda_per_s: 0.1
  RESCUE:
    value: 100.0
    start_s: 0.0
    end_s: 2000.0
    duration_s: 600.0
    lambda_per_s: 0.1
compatibility:
  QUAD:
  - TRACK
  CAR:
  - RESCUE
max_depth: 3
agents:
- id: 1
  type: QUAD
  x_m: 0.303197
  y_m: 5.153246
  z_m: 0.0
- id: 2
  type: QUAD
  x_m: -1.351282
  y_m: 5.140546
  z_m: 0.0
- id: 3
  type: CAR
  x_m: -0.596758
  y_m: 1.463285
  z_m: 0.0
- id: 4
  type: CAR
  x_m: 1.724662
  y_m: 1.364394
  z_m: 0.0
- id: 5
  type: CAR
  x_m: 0.473172
  y_m: -1.307086
  z_m: 0.0
tasks:
- id: 1
  type: TRACK
  x_m: 0.421645
  y_m: 0.808122
  z_m: 1.576857
  start_s: 75.351311
  end_s: 275.351311
- id: 2
  type: TRACK
  x_m: 0.040741
  y_m: -0.561708
  z_m: 0.806226
  start_s: 30.319483
  end_s: 230.319483
- id: 3
  type: TRACK
  x_m: -0.81959
  y_m: 3.752553
  z_m: 0.560818
  start_s: 20.345524
  end_s: 220.345524
- id: 4
  type: RESCUE
  x_m: 2.413317
  y_m: 5.2316
  z_m: 1.44958
  start_s: 48.519097
  end_s: 648.519097
- id: 5
  type: RESCUE
  x_m: -0.75399
  y_m: -0.375436
  z_m: 1.939851
  start_s: 54.122686
  end_s: 654.122686
- id: 6
  type: RESCUE
  x_m: -1.478605
  y_m: 2.864428
  z_m: 1.553366
  start_s: 51.606859
  end_s: 651.606859
- id: 7
  type: RESCUE
  x_m: 2.12784
  y_m: -1.22285
  z_m: 1.057179
  start_s: 61.30033
  end_s: 661.30033
network:
  graph: full
  range_m: .inf
  edges: []
  loss_prob: 0.0
cbba:
  mode: default
  score: mit
  bid_warping: false
  engine: auto
  max_rounds: 1000
