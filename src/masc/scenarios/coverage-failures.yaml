# The seed example with UAV failures: UAV 0 stops at 200 s, UAV 1 at 300 s; the others re-partition.
kind: coverage
name: failures at 200 s and 300 s
failures:
  - {uav: 0, t_s: 200}
  - {uav: 1, t_s: 300}
horizon_s: 600
seed: 0
