#pragma once
// The relative position measurement graph (003 I): which robot measures which, for given positions
// (nearest-k and the sensing range depend on them), and whether every robot can be localized.
#include <vector>

#include "core/formation/team.hpp"

namespace waymark::formation {

// Edges "i measures j" of the team's RPMG at stacked positions X, sorted by (i, j).
std::vector<Edge> rpmg_edges(const Team& team, const Eigen::VectorXd& X);
inline std::vector<Edge> rpmg_edges(const Team& team) { return rpmg_edges(team, team.stacked_positions()); }

// Throws waymark::Error when the steady state is not finite: no edges, coincident robots on an edge, or
// robots with no path (edges taken both ways: z_ij informs X_j - X_i) to a robot with an absolute sensor.
void require_localizable(const Team& team, const Eigen::VectorXd& X, const std::vector<Edge>& edges);

}  // namespace waymark::formation
