# How gusts and packet loss degrade the formation: the short formation scenario cut to 60 simulated
# seconds (about 0.1 s a run), gust strength x loss probability, 8 seeds each (100-107): 96 runs.
#   masc sweep examples/sweeps/formation-gusts.yaml --out runs/sweep-formation
name: formation, gusts x packet loss
kind: formation
shorten: true
overrides:
  duration_s: 60.0
  formation_start_s: 5.0
grid:
  wind.gusts.sigma_m_s: [0.0, 1.0, 2.0, 3.0]
  comms.loss_prob: [0.0, 0.3, 0.6]
seeds: {start: 100, count: 8}
