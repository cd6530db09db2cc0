#pragma once
// A formation as the scene draws it: plain data that the formation code (003) fills in; the scene
// does not compute anything about formations itself.
#include <Eigen/Core>
#include <string>
#include <optional>
#include <utility>
#include <vector>

namespace waymark::scene {

struct FormationRobot {
  std::string id;                                      // label, e.g. "1"
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // world m
  bool absolute_sensor = false;                        // carries an absolute position sensor (003 eq. 16)
  Eigen::Matrix2d P = Eigen::Matrix2d::Zero();         // its 2x2 block of P_inf (m^2); zero: no ellipse
};

struct FormationInput {
  std::vector<FormationRobot> robots;
  std::vector<std::pair<int, int>> edges;  // RPMG: robot i measures robot j (indices into robots)
  double p = 0.99;                         // the ellipses are the p-confidence ellipses of P
  double heading = 0.0;                    // phi_o, rad: an arrow shows the direction of travel
  double trace_P = -1.0;                   // trace(P_inf) for the legend; < 0: not shown
  double d_min = -1.0;                     // for the legend; < 0: not shown
  // A robot being dragged: where it stood and its P block when the drag began, drawn as a faint outline
  // under its live ellipse, so that the change shows as it happens.
  struct Before {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    Eigen::Matrix2d P = Eigen::Matrix2d::Zero();
    double exaggeration = 0.0;  // the ellipses' factor when the drag began, kept for its duration
  };
  std::optional<Before> before;
};

}  // namespace waymark::scene
