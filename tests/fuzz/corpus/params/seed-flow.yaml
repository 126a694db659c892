inertia_roll:
  initial: 0.03
mu_static:
  fixed: 0.8
