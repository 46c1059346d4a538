# Default formation scenario: the seed's UAVinit.m / parametersetting.m / flightpath.m (MASC manual, Part I).
# Three SB-III UAVs, UAV2 leads north, turns clockwise at 0.8 deg/s during 400-850 s; alongside formation
# (UAV1, UAV2, UAV3 East to West) until 1100 s, tandem (UAV2, UAV1, UAV3 North to South) until 1900 s,
# alongside after. Field reference: `masc schema formation`; meanings: docs/formation.md.
kind: formation
name: seed default
seed: 0
num_uav: 3
duration_s: 2800.0
formation_start_s: 60.0
loopnum: 3
control_dt_s: 1.0
leader_id: 2
envelope:
  v_min_m_s: 12.4
  v_max_m_s: 16.4
  a_max_m_s2: 3.0
  turn_rate_max_deg_s: 7.1
  bank_max_deg: 12.0
  climb_angle_max_deg: 13.0
spacing_m: 100.0
kv:
- - -1.0
  - 0.0
  - 0.0
- - 0.0
  - -1.0
  - 0.0
- - 0.0
  - 0.0
  - -1.0
kf:
- - 0.012
  - 0.0
  - 0.0
- - 0.0
  - 0.012
  - 0.0
- - 0.0
  - 0.0
  - 0.012
eps_a_m2: 0.1
rho_a_m: 19.9
r_a_m: 20.0
uavs:
- state:
    x_m: 100.0
    y_m: -100.0
    h_m: 300.0
    v_m_s: 14.4
    gamma_deg: 0.0
    psi_deg: 0.0
    phi_deg: 0.0
    omega_deg_s: 0.0
    cl_delta: 0.0
    thrust_delta_n: 0.0
  command:
    airspeed_m_s: 14.4
    altitude_m: 300.0
    yaw_deg: 0.0
- state:
    x_m: 0.0
    y_m: 0.0
    h_m: 300.0
    v_m_s: 14.4
    gamma_deg: 0.0
    psi_deg: 0.0
    phi_deg: 0.0
    omega_deg_s: 0.0
    cl_delta: 0.0
    thrust_delta_n: 0.0
  command:
    airspeed_m_s: 14.4
    altitude_m: 300.0
    yaw_deg: 0.0
- state:
    x_m: -100.0
    y_m: -100.0
    h_m: 300.0
    v_m_s: 14.4
    gamma_deg: 0.0
    psi_deg: 0.0
    phi_deg: 0.0
    omega_deg_s: 0.0
    cl_delta: 0.0
    thrust_delta_n: 0.0
  command:
    airspeed_m_s: 14.4
    altitude_m: 300.0
    yaw_deg: 0.0
shapes:
- start_s: 0.0
  name: alongside
  offsets:
  - - 1.0
    - 0.0
    - 0.0
  - - 0.0
    - 0.0
    - 0.0
  - - -1.0
    - 0.0
    - 0.0
- start_s: 1100.0
  name: tandem
  offsets:
  - - 0.0
    - 0.0
    - 0.0
  - - 0.0
    - 1.0
    - 0.0
  - - 0.0
    - -1.0
    - 0.0
- start_s: 1900.0
  name: alongside
  offsets:
  - - 1.0
    - 0.0
    - 0.0
  - - 0.0
    - 0.0
    - 0.0
  - - -1.0
    - 0.0
    - 0.0
frame: leader
wind:
  steady_m_s:
  - 0.0
  - 0.0
  segments: []
  gusts:
    sigma_m_s: 0.0
    tau_s: 20.0
leader_yaw:
- start_s: 0.0
  yaw_deg: 0.0
  rate_deg_s: 0.0
- start_s: 400.0
  yaw_deg: 0.0
  rate_deg_s: 0.8
- start_s: 850.0
  yaw_deg: 0.0
  rate_deg_s: 0.0
leader_path: air
leader_speed_margin_m_s: 1.5
slot_speed_margin_m_s: 0.3
model: sbiii
feedforward: true
max_track_offset_deg: 60.0
avoidance:
  enabled: true
  activation_m: 60.0
  horizon_s: 15.0
  gain: 3.0
  max_speed_m_s: 10.0
  right_bias: 0.5
  vertical_bias: 0.5
comms:
  range_m: 1000.0
  loss_prob: 0.0
  delay_steps: 0
