# Sweep (wallpush sweep): the slip limit on the spring plant (report section 10.2): force
# setpoint 2 to 20 N against the static friction coefficient 0.2 to 1.0 (kinetic 0.15, below every mu_s),
# under the report's disturbance (20 dBW), 10 seeds per point. Maps of the share of runs that
# slip, saturate or diverge; the boundary search bisects the force, for each mu_s, for the
# largest force at which the slip probability stays under 5 %. Needs a build with the sim2d
# module (plant: spring2d).
name: slip-limit-force-friction
description: "Force setpoint against static friction on the spring plant: where it slips"
scenario:
 "duration: 10.0         # s
  time_step: 0.001       # s
  plant: spring2d
  vehicle: report
  saturation: true
  controller: {type: contact, rate: 50}
  setpoints: {force: 8.0}
  disturbance: {power_dbw: 20}
  friction: {static: 0.8, kinetic: 0.15}
  output: {rate: 50, plots: false}
seed: 102
seeds: 10
axes:
  - key: setpoints.force          # N
     drops from the report's 50 Hz to 10 Hz (zero-order hold, 1 ms plant step), over the force
# setpoiÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿnt, un- {key: setp                # N
