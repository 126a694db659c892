sensor: {format: ati_demo, rate: 1e13, clock_offset: -1e6}
