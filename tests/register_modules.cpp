// tests/register_modules.cpp: registers the program's modules (src/app/modules.cpp) when a test
// executable starts, so its scenarios may name any plant the program knows. Linked into the
// suites that parse scenarios of modules outside the core.
#include "modules.hpp"

namespace {
const bool registered = (wallpush::app::register_modules(), true);
}  // namespace
