rate: 250
max_gap: 0.05
min_segment: 0.1
streams:
  sensor:
    file: log_sensor.csv
    time: time
    clock_offset: estimate
    max_offset: 0.05
    columns:
      force_normal: {column: force_normal, scale: 1, offset: 0}
      force_lateral: force_lateral
      force_vertical: force_vertical
  mocap:
    file: log_mocap.csv
    time: {column: time, unit: s}
    columns: {contact_yaw: contact_yaw, contact_pitch: contact_pitch, roll: roll, pitch: pitch}
  fc:
    file: log_fc.csv
    time: {column: time}
    clock_offset: 0
    columns: {thrust: thrust, torque_roll: torque_roll, torque_pitch: torque_pitch, torque_yaw: torque_yaw}
