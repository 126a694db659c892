// wallpush/fit.hpp: umbrella header of wallpush::fit, the identification of inertias and friction
// from lab logs.
#pragma once

#include "wallpush/fit/fit_report.hpp"
#include "wallpush/fit/fit_request.hpp"
#include "wallpush/fit/friction_fit.hpp"
#include "wallpush/fit/gmm.hpp"
#include "wallpush/fit/inertia_fit.hpp"
#include "wallpush/fit/multibody_fit.hpp"
#include "wallpush/fit/parameters.hpp"
