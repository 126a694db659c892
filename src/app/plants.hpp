// app/plants.hpp: the program's choice of plant for a scenario (`plant:`), the one place that
// knows every plant module (core rigid, sim2d spring). Used by `run`, `sweep` and `fit`.
#pragma once

#include <string>

#include "wallpush/run.hpp"

namespace wallpush::app {

/// Runs the scenario on the plant it names; the sink receives the plant's columns.
RunSummary run_on_plant(const Scenario& s, SampleSink* sink, Controller* controller = nullptr);

/// Number of plant-specific time-series columns (after common_columns()).
std::size_t plant_extra_columns(const Scenario& s);

/// Extra plots for the plant (e.g. slip shading for spring2d).
std::vector<PlotSpec> plant_plots(const Scenario& s);

}  // namespace wallpush::app
