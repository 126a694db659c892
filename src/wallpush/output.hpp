// wallpush/output.hpp: writing a run's results (umbrella header): atomically published
// folders and files (output_files.hpp), the time series as CSV (csv_sink.hpp), the bounded plot
// data (plot_envelope.hpp) and the gnuplot PNGs (plots.hpp).
#pragma once

#include "wallpush/csv_sink.hpp"
#include "wallpush/output_files.hpp"
#include "wallpush/plot_envelope.hpp"
#include "wallpush/plots.hpp"
