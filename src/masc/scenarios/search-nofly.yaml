# Two no-fly polygons and a block of buildings that hide the ground from the cameras.
kind: search
name: no-fly zones and buildings, 3 UAVs
seed: 0
region:
  no_fly:
    - [[500, 600], [800, 600], [800, 900], [500, 900]]
    - [[1300, 1200], [1600, 1250], [1550, 1600], [1250, 1500]]
  buildings:
    - {polygon: [[1000, 300], [1075, 300], [1075, 375], [1000, 375]], height_m: 40}
    - {polygon: [[1200, 400], [1250, 400], [1250, 500], [1200, 500]], height_m: 60}
    - {polygon: [[300, 1400], [400, 1400], [400, 1450], [300, 1450]], height_m: 30}
    - {polygon: [[1700, 700], [1750, 700], [1750, 800], [1700, 800]], height_m: 50}
