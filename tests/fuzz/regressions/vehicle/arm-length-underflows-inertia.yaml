arm_length: 2.3e-320
