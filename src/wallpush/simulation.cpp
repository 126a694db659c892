// wallpush/simulation.cpp: the column names shared by every plant's time series.
#include "wallpush/simulation.hpp"

#include <cmath>

namespace wallpush {

std::vector<std::string> common_columns() {
  return {"t",          "contact_yaw",   "contact_yaw_rate", "contact_pitch",  "contact_pitch_rate",
          "roll",       "roll_rate",     "pitch",            "pitch_rate",     "thrust",
          "torque_roll", "torque_pitch", "torque_yaw",       "force_normal",   "force_lateral",
          "force_vertical", "setpoint_force", "setpoint_contact_yaw", "saturated"};
}

std::string first_non_finite(const Measurement& y) {
  const std::pair<const char*, double> q[] = {
      {"contact_yaw", y.contact_yaw}, {"contact_yaw_rate", y.contact_yaw_rate}, {"contact_pitch", y.contact_pitch},
      {"contact_pitch_rate", y.contact_pitch_rate}, {"roll", y.roll}, {"roll_rate", y.roll_rate}, {"pitch", y.pitch},
      {"pitch_rate", y.pitch_rate}, {"yaw", y.yaw}, {"yaw_rate", y.yaw_rate}, {"x", y.x}, {"y", y.y}, {"z", y.z},
      {"vx", y.vx}, {"vy", y.vy}, {"vz", y.vz}};
  for (const auto& [name, v] : q)
    if (!std::isfinite(v)) return name;
  return "";
}

std::string first_non_finite(const Command& u) {
  if (!std::isfinite(u.thrust)) return "thrust";
  if (!std::isfinite(u.torque_roll)) return "torque_roll";
  if (!std::isfinite(u.torque_pitch)) return "torque_pitch";
  if (!std::isfinite(u.torque_yaw)) return "torque_yaw";
  return "";
}

std::string first_non_finite(const WallForce& f) {
  if (!std::isfinite(f.normal)) return "force_normal";
  if (!std::isfinite(f.lateral)) return "force_lateral";
  if (!std::isfinite(f.vertical)) return "force_vertical";
  return "";
}

}  // namespace wallpush
