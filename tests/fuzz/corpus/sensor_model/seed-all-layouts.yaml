sensor: {format: ati_demo, rate: 1000, clock_offset: 0}
mocap: {format: motive, rate: 200}
fc: {format: ulog2csv, rate: 100, dropouts: {every: 0}}
