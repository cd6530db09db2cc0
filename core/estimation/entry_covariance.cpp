#include "core/estimation/entry_covariance.hpp"

#include <algorithm>

namespace waymark::estimation {

Eigen::Vector3d entry_sd(const model::RobotProfile& profile) {
  return {std::max(profile.sigma0[0], min_entry_sd_position), std::max(profile.sigma0[1], min_entry_sd_position),
          std::max(profile.sigma0[2], min_entry_sd_heading)};
}

double entry_scale(const model::RobotProfile& profile, double p_min, double d_max) {
  const Eigen::Vector3d sd = entry_sd(profile);
  const double half = d_max / (2.0 * confidence_scale(p_min));
  return std::max(1.0, half * half / std::max(sd[0] * sd[0], sd[1] * sd[1]));
}

}  // namespace waymark::estimation

namespace waymark::estimation {

std::string AreaEntry::holding_text() const {
  std::string out = std::to_string(holding) + " of " + std::to_string(lanes) + " lanes";
  if (turns > 0) out += " and " + std::to_string(turns_holding) + " of " + std::to_string(turns) + " turns";
  return out;
}

}  // namespace waymark::estimation
