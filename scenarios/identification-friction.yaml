# Friction identification on the spring plant: stick-slip from brake releases.
# The brake holds the end-effector (mu_s 0.8, mu_k 0.6) while the vehicle pushes 7.27 N; five
# times the force ramps down to 1.5 N over 1 s, the brake is released to mu_s 0.3, mu_k 0.2
# for 3 s (then the force ramps back up), and meanwhile the
# wall-slide controller moves the tip 0.1 m along the wall and back (alternating directions):
# the lateral force ramps up until break-away at mu_s F_n, then the tip slides against
# mu_k F_n. The truth the fit must recover is the released pair (0.3, 0.2); tests/fit checks
# recovery within 0.03 and the 95 % intervals over 20 seeds (disturbance and sensor noise).
#   wallpush run scenarios/identification-friction.yaml -o out/ident-friction --lab-log out/friction-log.csv
#   wallpush fit out/friction-log.csv --discretisation euler -o out/friction-fit
description: "Friction identification: five brake releases, stick-slip along the wall (spring plant)"
duration: 31           # s
time_step: 0.001         # s
plant: spring2d
vehicle: report
controller:
  type: wall-slide       # the contact controller inside the wall-traversal law (W1-W10: sliding/)
  rate: 50               # Hz
  # the wall-slide gains: slide mode while mu_s(t) < release_below
  release_below: 0.5
  kp: 1.5                # roll setpoint per m of tip error, rad/m
  kd: 1.0                # rad s/m
  max_roll: 0.04         # rad: T sin(0.04) ~ 0.55 N lateral, above mu_s F_n = 0.3 N
  yaw_kp: 6.0            # N m/rad
  yaw_kd: 0.8            # N m s/rad
setpoints:
  force: [[0, 7.27], [1, 7.27], [2, 1], [5, 1], [6, 7.27], [7, 7.27], [8, 1], [11, 1], [12, 7.27], [13, 7.27], [14, 1], [17, 1], [18, 7.27], [19, 7.27], [20, 1], [23, 1], [24, 7.27], [25, 7.27], [26, 1], [29, 1], [30, 7.27], [31, 7.27]]   # N
  lateral: [[0, 0], [1, 0], [2.3, 0], [4.3, 0.1], [7, 0.1], [8.3, 0.1], [10.3, 0], [13, 0], [14.3, 0], [16.3, 0.1], [19, 0.1], [20.3, 0.1], [22.3, 0], [25, 0], [26.3, 0], [28.3, 0.1], [31, 0.1]]   # m, end-effector target along the wall
spring:
  stiffness: 1.0e5       # N/m
  damping: 60            # N s/m
friction:                # the brake: on 0.8 / 0.6, released 0.3 / 0.2
  static: [[0, 0.8], [2, 0.8], [2, 0.3], [5, 0.3], [5, 0.8], [8, 0.8], [8, 0.3], [11, 0.3], [11, 0.8], [14, 0.8], [14, 0.3], [17, 0.3], [17, 0.8], [20, 0.8], [20, 0.3], [23, 0.3], [23, 0.8], [26, 0.8], [26, 0.3], [29, 0.3], [29, 0.8]]
  kinetic: [[0, 0.6], [2, 0.6], [2, 0.2], [5, 0.2], [5, 0.6], [8, 0.6], [8, 0.2], [11, 0.2], [11, 0.6], [14, 0.6], [14, 0.2], [17, 0.2], [17, 0.6], [20, 0.6], [20, 0.2], [23, 0.2], [23, 0.6], [26, 0.6], [26, 0.2], [29, 0.2], [29, 0.6]]
  stick_velocity: 0.001  # m/s
disturbance:
  power_dbw: 0           # dBW per sample (sigma 1 rad/s^2): every seed slides its own way
seed: 1
output:
  rate: 1000             # Hz: the lab log's sensor rate
  plots: false
