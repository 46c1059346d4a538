# Five targets moving at 2 m/s (random waypoints); maps age and spread between looks.
kind: search
name: moving targets at 2 m/s, 3 UAVs
seed: 0
targets:
  count: 5
  motion: moving
  speed_m_s: 2.0
