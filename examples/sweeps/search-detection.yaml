# How the search team's results depend on its camera's detection probability and on the planner.
# The short search scenario (a 600 m square, 2 UAVs, 2 targets, 4 simulated minutes), 3 x 2 parameter sets,
# 10 seeds each (report seeds, 100-109): 60 runs of a few seconds each.
#   masc sweep examples/sweeps/search-detection.yaml --out runs/sweep-search
name: search, detection probability x planner
kind: search
shorten: true
grid:
  sensing.pd: [0.6, 0.8, 0.95]
  planning.planner: [sweep, centroid]
seeds: {start: 100, count: 10}
