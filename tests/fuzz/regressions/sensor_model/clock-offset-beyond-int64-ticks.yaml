sensor: {format: ati_demo, clock_offset: -1e300}
