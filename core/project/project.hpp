#pragma once
// The project: plain data, as the file holds it.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/formation/formation_json.hpp"
#include "core/model/area.hpp"
#include "core/model/region.hpp"
#include "core/model/robot_profile.hpp"
#include "core/model/sensor.hpp"
#include "core/model/trajectory.hpp"
#include "core/project/floorplan.hpp"
#include "core/project/montecarlo_section.hpp"

namespace waymark::project {

struct Landmark {
  std::string id;  // stable across edits and re-plans
  double x = 0.0, y = 0.0;
  std::optional<double> height;  // mounting height, m (else the project's default_landmark_height)
  std::optional<double> yaw;     // rad, the marker's orientation in the plan (square fiducials)
  bool fixed = false;            // already installed: placement keeps it
  std::string label;
  int number = 0;  // 1..: the number on the plan and the NAV350 id (numbering.hpp); 0: not numbered yet
  Eigen::Vector2d position() const { return {x, y}; }
  friend bool operator==(const Landmark&, const Landmark&) = default;
};

// The largest p_min a project may ask for, 1 - 1e-5 (c = 4.80): beyond it the ellipses grow on (c = 8.6 at
// 1 - 1e-16, some thousands of markers on a warehouse) for a guarantee no Monte Carlo run of a practical size
// can confirm (it needs of the order of 1 / (1 - p_min) episodes per route).
inline constexpr double max_p_min = 0.99999;

struct MountingConstraints {
  std::vector<model::Polygon> allowed;    // empty: the whole hall
  std::vector<model::Polygon> forbidden;  // lights, sprinklers, skylights
  double min_spacing = 0.0;               // m between landmarks
  // The floor-plan layers whose outlines carry landmarks (walls, columns, rack uprights): a surface-mounted
  // profile's candidates lie along them (docs/model.md, Line of sight). Absent: the layers that occlude.
  std::optional<std::vector<std::string>> surfaces;
  double surface_spacing = 0.5;  // m between candidates along a surface
  friend bool operator==(const MountingConstraints&, const MountingConstraints&) = default;
};

// What the printed plan's title block says of the document (JSON "sheet").
struct SheetInfo {
  std::string author, revision, date;  // date as the user writes it (ISO 8601 recommended); empty: export day
  double north_deg = 0.0;              // where north is on the plan, degrees counter-clockwise from +y
  friend bool operator==(const SheetInfo&, const SheetInfo&) = default;
};

struct Project {
  std::string name;
  std::string description;
  SheetInfo sheet;
  Eigen::Vector4d bounds{0.0, 0.0, 15.0, 15.0};  // the hall: x0, y0, x1, y1 in m
  model::RobotProfile robot;
  model::SensorType sensor = model::SensorType::range_bearing;
  double p_min = 0.99;                   // in (0, max_p_min]
  double d_max = 0.5;                    // m, global
  std::optional<double> ceiling_height;  // m: ceiling markers, the camera model, glTF, installation list
  std::vector<model::TrajectorySpec> trajectories;
  std::vector<model::Region> regions;
  // Free-navigation areas: floors driven on any path (docs/model.md, Free navigation); absent in the file: none.
  std::vector<model::Area> areas;
  std::vector<Landmark> landmarks;
  MountingConstraints mounting;
  // Feature sections, parsed once when the file is read, into the feature's own types.
  std::optional<project::MonteCarloSection> montecarlo;  // absent: the defaults
  std::optional<formation::FormationSection> formation;  // absent: the project has no formation
  std::optional<Floorplan> floorplan;                    // absent: no plan imported
  std::optional<MarkerCodes> installation;               // the marker codes printed so far
  // Kept as JSON: "placement" (no feature reads it yet).
  nlohmann::json placement = nlohmann::json::object();
  nlohmann::json extra = nlohmann::json::object();  // top-level keys this build does not know, verbatim

  MonteCarloSettings montecarlo_settings() const { return montecarlo ? montecarlo->settings : MonteCarloSettings{}; }
  // The run another tool recorded in the file, for the sinks that show one.
  std::optional<MonteCarloSummary> recorded_montecarlo() const {
    return montecarlo ? montecarlo->recorded : std::nullopt;
  }

  std::vector<Eigen::Vector2d> landmark_positions() const;
  // The deviation bound of area i: its own d_max, else the project's.
  double area_d_max(size_t i) const { return areas.at(i).d_max.value_or(d_max); }
  // An imported area: it replaces the area of its name, or is added (import-layout, import-floorplan).
  void put_area(model::Area a) {
    for (auto& b : areas)
      if (b.name == a.name) {
        b = std::move(a);
        return;
      }
    areas.push_back(std::move(a));
  }
  double area_speed(size_t i) const { return areas.at(i).speed.value_or(robot.cruise_speed); }
  // The mounting height of a landmark without its own: the profile's, else the ceiling's.
  std::optional<double> default_landmark_height() const;
  // Heights above the sensor (docs/model.md, Hardware sensors): of a landmark without its own height, and
  // of each landmark; 0 where no height is known (the planar models).
  double default_dz() const;
  std::vector<double> landmark_dz() const;
  // The field of view of a landmark at the default height (its r_max: how far the sensor reaches).
  model::Annulus view() const { return model::field_of_view(sensor, robot, default_dz()); }
  // The floor-plan layers placement mounts landmarks on: none unless the profile is surface-mounted; then
  // mounting.surfaces, or when it is absent the layers that occlude.
  std::vector<const PlanLayer*> mounting_surfaces() const;
};

}  // namespace waymark::project
