#pragma once
// Named robot profiles beside `reference`: sensors people install, each with where its figures come
// from (docs/model.md, Hardware sensors). A project names one in robot.profile; its keys override.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/robot_profile.hpp"

namespace waymark::model {

struct HardwareProfile {
  RobotProfile profile;                  // profile.name is the key, profile.source says where the figures come from
  SensorType sensor;                     // the sensor this hardware is (the project's "sensor")
  std::string title;                     // for menus
  std::optional<double> ceiling_height;  // m, the hall this profile was sized for (camera profiles)
};

const std::vector<HardwareProfile>& hardware_profiles();
// The profile of that name (reference included), or none.
std::optional<RobotProfile> hardware_profile(std::string_view name);

}  // namespace waymark::model
