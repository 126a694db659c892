rate: 500
min_segment: 0.1
