// wallpush/simulation.cpp: the column names shared by every plant's time series.
#include "wallpush/simulation.hpp"

namespace wallpush {

std::vector<std::string> common_columns() {
  return {"t",          "contact_yaw",   "contact_yaw_rate", "contact_pitch",  "contact_pitch_rate",
          "roll",       "roll_rate",     "pitch",            "pitch_rate",     "thrust",
          "torque_roll", "torque_pitch", "torque_yaw",       "force_normal",   "force_lateral",
          "force_vertical", "setpoint_force", "setpoint_contact_yaw", "saturated"};
}

}  // namespace wallpush
