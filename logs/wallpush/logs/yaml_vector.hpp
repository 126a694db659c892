// wallpush/logs/yaml_vector.hpp: the three-number keys of the fit module's YAML files (the
// mapping's rigid_body.contact_point, the sensor model's contact_point and torque_scale), read
// through the core's strict MapReader.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "wallpush/yaml_reader.hpp"

namespace wallpush::logs {

/// Three finite numbers at `key` (a point, one value per axis), or nullopt when the key is absent
/// or null (read either way, as MapReader::optional_number); a list of another length fails
/// with `count_problem` (an InputError naming the file, line and key).
inline std::optional<std::array<double, 3>> optional_vector3(const MapReader& r, const std::string& key,
                                                             const std::string& count_problem) {
  if (!r.has(key)) {
    r.node(key);
    return std::nullopt;
  }
  const std::vector<double> v = r.numbers(key);
  if (v.size() != 3) r.fail(key, count_problem);
  return std::array<double, 3>{v[0], v[1], v[2]};
}

}  // namespace wallpush::logs
