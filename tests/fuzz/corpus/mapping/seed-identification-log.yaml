# Mapping written by wallpush run --lab-log: three streams at their own rates and clocks.
rate: 500
min_segment: 0.1   # Hz, common time base
streams:
  sensor:
    file: log_sensor.csv
    time: {column: time, unit: s}
    clock_offset: 0.012   # s
    columns:
      force_normal: force_normal
      force_lateral: force_lateral
      force_vertical: force_vertical
  mocap:
    file: log_mocap.csv
    time: {column: time, unit: s}
    clock_offset: 0   # s
    columns:
      contact_yaw: contact_yaw
      contact_yaw_rate: contact_yaw_rate
      contact_pitch: contact_pitch
      contact_pitch_rate: contact_pitch_rate
      roll: roll
      roll_rate: roll_rate
      pitch: pitch
      pitch_rate: pitch_rate
  fc:
    file: log_fc.csv
    time: {column: time, unit: s}
    clock_offset: 0   # s
    columns:
      thrust: thrust
      torque_roll: torque_roll
      torque_pitch: torque_pitch
      torque_yaw: torque_yaw
      setpoint_force: setpoint_force
      setpoint_contact_yaw: setpoint_contact_yaw
