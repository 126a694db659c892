duration: 0.5
vehicle: report-quadrotor.yaml
