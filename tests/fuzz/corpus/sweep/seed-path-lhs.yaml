scenario: base.yaml
design: {latin_hypercube: 16}
seeds: 2
axes:
  - {key: setpoints.force, from: 1, to: 30, steps: 2, scale: log}
  - {key: setpoints.contact_yaw, values: [-0.1, 0.1]}
classify: {saturation_fraction: 0.1}
