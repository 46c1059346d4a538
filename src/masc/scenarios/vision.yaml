# VisDet: detect and track a quadrotor in a seeded synthetic video with the shipped outdoor classifier,
# then geolocate it from one and from two observer UAVs.
kind: vision
name: VisDet default - synthetic outdoor video
seed: 7
classifier: outdoor
config:
  frame_320_240: false
  min_neighbors_s1: 15
  min_neighbors_s2: 4
  scale_factor_s1: 1.05
  scale_factor_s2: 1.05
  min_size_px: 16
  max_size_px: 220
  track_sigma_px: 10.0
video:
  n_frames: 120
  fps: 20.0
  size_min_px: 24.0
  size_max_px: 70.0
  background: outdoor
  absent_from_frame: 60
  absent_to_frame: 72
geolocation:
  range_m: 12.0
  pixel_sigma_px: 2.5
  size_sigma: 0.1
  n_runs: 20
