# Friction identification on plant spring3d: break-away in several directions
# of the wall plane. The report's vehicle and contact controller (no wall-slide controller), the
# brake on at mu_s = mu_k = 0.8; eight times the brake is released to the truth, mu_s 0.3 and
# mu_k 0.25, and a tangential load ramps through the cone until the tip breaks away:
#   sideways (+y, -y; releases 1, 3, 5, 7): at 7.27 N the contact-yaw setpoint ramps to +-0.4 rad,
#     the tip breaks away at contact yaw 0.28 rad (tan 0.28 F beside the tip's weight m_e g:
#     first-slip direction -0.2 rad from +y, 2.9 rad from -y, the weight pulling it down);
#   diagonal (releases 2, 4, 6, 8): the push falls to 2.4 N (the weight is then 0.13 of it) and
#     the contact yaw ramps to +-0.35 rad: it breaks away down and sideways (-0.5 to -0.85 rad,
#     -2.4 to -2.6 rad).
# The brake engages again 55-85 ms after the onset, before the accelerating slide diverges, so
# the end of each slide (some 20 % of its samples) runs at the brake's 0.8, which the fit's
# Cauchy loss must reject (the truth's mu_k 0.25 is close to mu_s to keep that share small; at
# 0.2 the share is 25 % and mu_k is biased by +0.02 to +0.045). No straight-down slips (the push
# below m_e g / mu_s = 1.08 N): the falling tip lifts off and the run diverges
# (spring3d/README.md, the friction fit). -20 dBW of disturbance (the onsets within
# +-5 ms over the seeds, so the brake's timing holds for every seed) and the default sensor
# model's noise (forces 0.05 N, slip velocity 2 mm/s, no spikes: lab_log_writer.hpp).
#   wallpush run scenarios/identification-friction-3d.yaml -o out/ident-friction-3d --lab-log out/friction-3d-log.csv
#   wallpush fit out/friction-3d-log.csv --discretisation euler -o out/friction-3d-fit
# fit.json then lists each break-away event's time, ratio and first-slip direction
# (break_away_events). Measured over 346 seeds: mu_k worst error 0.0064, mu_s 0.0117, both
# intervals calibrated (99.4 and 93.1 %): docs/validation.md.
duration: 29   # s
time_step: 0.001   # s
plant: spring3d
vehicle: report
controller:
  type: contact
  rate: 50   # Hz
setpoints:
  force: [[0, 7.27], [4.8, 7.27], [5.3, 2.4], [6.9, 2.4], [7.4, 7.27], [11.8, 7.27], [12.3, 2.4], [13.9, 2.4], [14.4, 7.27], [18.8, 7.27], [19.3, 2.4], [20.9, 2.4], [21.4, 7.27], [25.8, 7.27], [26.3, 2.4], [27.9, 2.4], [28.4, 7.27], [29, 7.27]]   # N
  contact_yaw: [[0, 0], [1.5, 0], [2.7, 0.4], [3.7, 0], [5.3, 0], [6.3, 0.35], [6.9, 0], [8.5, 0], [9.7, -0.4], [10.7, 0], [12.3, 0], [13.3, -0.35], [13.9, 0], [15.5, 0], [16.7, 0.4], [17.7, 0], [19.3, 0], [20.3, 0.35], [20.9, 0], [22.5, 0], [23.7, -0.4], [24.7, 0], [26.3, 0], [27.3, -0.35], [27.9, 0], [29, 0]]   # rad
spring:
  stiffness: 1.0e5   # N/m
  damping: 60   # N s/m
friction:
  static: [[0, 0.8], [1, 0.8], [1, 0.3], [3, 0.3], [3, 0.8], [4.5, 0.8], [4.5, 0.3], [6.585, 0.3], [6.585, 0.8], [8, 0.8], [8, 0.3], [10, 0.3], [10, 0.8], [11.5, 0.8], [11.5, 0.3], [13.585, 0.3], [13.585, 0.8], [15, 0.8], [15, 0.3], [17, 0.3], [17, 0.8], [18.5, 0.8], [18.5, 0.3], [20.585, 0.3], [20.585, 0.8], [22, 0.8], [22, 0.3], [24, 0.3], [24, 0.8], [25.5, 0.8], [25.5, 0.3], [27.585, 0.3], [27.585, 0.8]]   # mu_s: the brake 0.8, released 0.3
  kinetic: [[0, 0.8], [1, 0.8], [1, 0.25], [3, 0.25], [3, 0.8], [4.5, 0.8], [4.5, 0.25], [6.585, 0.25], [6.585, 0.8], [8, 0.8], [8, 0.25], [10, 0.25], [10, 0.8], [11.5, 0.8], [11.5, 0.25], [13.585, 0.25], [13.585, 0.8], [15, 0.8], [15, 0.25], [17, 0.25], [17, 0.8], [18.5, 0.8], [18.5, 0.25], [20.585, 0.25], [20.585, 0.8], [22, 0.8], [22, 0.25], [24, 0.25], [24, 0.8], [25.5, 0.8], [25.5, 0.25], [27.585, 0.25], [27.585, 0.8]]   # mu_k: the brake 0.8, released 0.25
  stick_velocity: 0.001   # m/s
disturbance:
  power_dbw: -20   # dBW per sample
seed: 1
output:
  rate: 1000   # Hz: the lab log's sensor rate
  plots: false

