#pragma once
// The entry covariance of a free-navigation area's lanes (docs/model.md, Free navigation, Entry covariance):
// Sigma_in = mu diag(entry_sd)^2, the profile's start shape scaled so that its position ellipse takes half
// the area's d_max, mu = max(1, (d_max / (2 c))^2 / max(sd_x, sd_y)^2). A lane starts from it, and its
// guarantee at a step t >= 1 also asks that the filter covariance stay within it: Sigma_t <= Sigma_in, that
// is lambda_max(W Sigma_t W) <= mu with W = diag(entry_sd)^-1, so that a robot turning into the next lane
// brings no more than that lane was analysed from.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/estimation/deviation.hpp"
#include "core/project/project.hpp"

namespace waymark::estimation {

// The shape's floor, so that a profile with an exact start (sigma0 = 0) still has an entry covariance.
inline constexpr double min_entry_sd_position = 1e-3;  // m
inline constexpr double min_entry_sd_heading = 1e-3;   // rad

// The standard deviations that shape the entry covariance: the profile's sigma0, each at least its floor.
Eigen::Vector3d entry_sd(const model::RobotProfile& profile);
// mu of an area with deviation bound d_max.
double entry_scale(const model::RobotProfile& profile, double p_min, double d_max);

// What the analysis says of one area.
struct AreaEntry {
  std::string name;
  double scale = 1.0;  // mu
  Eigen::Matrix3d Sigma_in = Eigen::Matrix3d::Zero();
  int lanes = 0;
  int holding = 0;      // lanes whose guarantee holds at every step
  int turns = 0, turns_holding = 0;
  double length = 0.0;  // m of lanes and turns
  // The largest lambda_max(W Sigma_t W) / mu over the lanes' steps: above 1 the filter covariance leaves the
  // entry covariance somewhere (analyze names the lanes where).
  double carry = 0.0;
  bool holds() const { return holding == lanes && turns_holding == turns; }
  // "1830 of 1832 lanes and 6012 of 6012 turns" (no turns: the lanes alone).
  std::string holding_text() const;
};

}  // namespace waymark::estimation
