// wallpush/controller.hpp: the one controller interface. The loop calls update() every
// period() seconds of simulated time and holds the command in between (zero-order hold);
// a user's own controller implements the same interface and runs on every plant.
#pragma once

#include <string>

#include "wallpush/types.hpp"

namespace wallpush {

/// A discrete-time controller: from time, measured state and setpoints to a command.
class Controller {
 public:
  virtual ~Controller() = default;
  /// Short name for outputs ("contact", "contact-rate", "baseline", or the user's).
  virtual std::string name() const = 0;
  /// Update period, s. Must be a whole multiple of the plant time step.
  virtual double period() const = 0;
  /// Restores the initial internal state (called before each run).
  virtual void reset() {}
  /// The command for the next period. t in s; measurement and setpoints in SI units.
  virtual Command update(double t, const Measurement& y, const Setpoints& sp) = 0;
};

}  // namespace wallpush
