# L-shaped region: the 2 km square minus its north-east 1 km quadrant (non-convex).
kind: search
name: L-shaped region, 3 UAVs
seed: 0
region:
  outer: [[0, 0], [2000, 0], [2000, 1000], [1000, 1000], [1000, 2000], [0, 2000]]
