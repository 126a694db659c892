min_segment: 0.01
streams:
  ft:
    file: ft.csv
    format: ati
    columns: {force_normal: {column: Fz, scale: -1}, force_lateral: Fy, force_vertical: Fx}
  body:
    file: take.csv
    format: motive
    quaternion: {w: Box/Rotation/W, x: Box/Rotation/X, y: Box/Rotation/Y, z: Box/Rotation/Z, frame: motive, wall_yaw: 0.1}
    columns: {contact_pitch: "Box:Marker2/Position/X"}
  att:
    file: log_vehicle_attitude_0.csv
    format: ulog2csv
    clock_offset: -1
    quaternion: {w: "q[0]", x: "q[1]", y: "q[2]", z: "q[3]", frame: frd}
    columns: {thrust: rollspeed, torque_roll: rollspeed, torque_pitch: rollspeed, torque_yaw: rollspeed}
