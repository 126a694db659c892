# Sensor model of the shipped identification log (wallpush run ... --lab-log FILE.yaml THIS):
# a force/torque sensor at 500 Hz whose clock runs 12 ms behind, motion capture at 200 Hz,
# flight-controller commands at 100 Hz. Noise is one standard deviation per sample.
seed: 11
sensor: {rate: 500, clock_offset: 0.012, force_noise: 0.05}      # Hz, s, N
mocap: {rate: 200, clock_offset: 0.0, angle_noise: 0.002, rate_noise: 0.01}   # Hz, s, rad, rad/s
fc: {rate: 100, clock_offset: 0.0, command_noise: 0.0}           # Hz, s, N and N m
