// tests/register_modules.cpp: registers the program's modules (modules/wallpush/modules/modules.cpp) when a test
// executable starts, so its scenarios may name any plant the program knows. Linked into the
// suites that parse scenarios of modules outside the core.
#include "wallpush/modules/modules.hpp"

namespace {
const bool registered = (wallpush::modules::register_modules(), true);
}  // namespace
