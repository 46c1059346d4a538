# Six UAVs from the south-west corner, same square and targets.
kind: search
name: 2 km square, 6 UAVs from a corner
seed: 0
uavs:
  count: 6
