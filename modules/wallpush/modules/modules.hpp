// modules/wallpush/modules/modules.hpp: the list of registered modules beyond the core's own (registry.hpp).
// The one place that names every plant and controller module outside the core; the program, the
// conformance tests and every test of a scenario on a module's plant call it.
#pragma once

namespace wallpush::modules {

/// Registers every module of this build (idempotent, call before any scenario is parsed).
void register_modules();

}  // namespace wallpush::modules
