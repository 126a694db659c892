// wallpush/commands/fit_command.hpp: `wallpush fit`'s options over the fit's own request
// (fit::FitRequest, fit::run_fit): the program (app/cmd_fit.cpp) and the Python package
// (wallpush.fit) take them from this one schema and both call fit_command.
#pragma once

#include "wallpush/commands/options.hpp"
#include "wallpush/fit/fit_request.hpp"

namespace wallpush::commands {

/// `wallpush fit`'s options (names, fields, help with units); the values are checked by
/// fit::run_fit.
const Schema<fit::FitRequest>& fit_options();

/// Runs the fit of `r` (fit::run_fit): `wallpush fit` itself.
fit::FitOutcome fit_command(const fit::FitRequest& r);

}  // namespace wallpush::commands
