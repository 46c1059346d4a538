# The seed example launched from a corner: the start box (250 m) sits at the south-west corner.
kind: coverage
name: start near a corner
start: {centre_m: [150, 150], width_m: 250, heading: outward}
horizon_s: 600
seed: 0
