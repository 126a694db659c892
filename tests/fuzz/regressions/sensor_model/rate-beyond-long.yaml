fc: {format: ulog2csv, rate: 1e300}
