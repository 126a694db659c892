// wallpush/fit/solver_interrupt.hpp: a Ceres iteration callback that ends a solve when the
// process-wide interrupt request (wallpush/interrupt.hpp: SIGINT/SIGTERM in the program, Ctrl-C
// in the Python package) is set, so a long fit stops within one solver iteration. run_fit then
// throws Interrupted before anything is written.
#pragma once

#include <ceres/iteration_callback.h>
#include <ceres/solver.h>

#include "wallpush/interrupt.hpp"

namespace wallpush::fit {

/// Returns SOLVER_ABORT once interrupt_requested() is set, SOLVER_CONTINUE otherwise.
class SolverInterrupt final : public ceres::IterationCallback {
 public:
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return interrupt_requested().load() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }
};

/// Adds the (stateless, process-wide) SolverInterrupt to a solve's callbacks.
inline void stop_on_interrupt(ceres::Solver::Options* so) {
  static SolverInterrupt callback;
  so->callbacks.push_back(&callback);
}

}  // namespace wallpush::fit
