// waymark import-layout PROJECT LAYOUT.json [--layout ID | --level L] [--vehicle-type T]
//                       [--vehicle-width M] [--zone-d-max M] [--zone-size M] -o OUT: routes from a VDMA LIF layout
//                       (core/imports/lif_import.hpp).
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "core/base/format.hpp"
#include "core/base/input_files.hpp"
#include "core/jobs/imports.hpp"
#include "core/project/project_file.hpp"

namespace waymark::app {

void register_import_layout(CLI::App& app) {
  auto* sub = app.add_subcommand("import-layout",
                                 "Routes from a VDMA LIF layout (edges, NURBS trajectories, stations) into a project");
  struct Options {
    std::string project, layout, out;
    std::optional<std::string> layout_id, level, vehicle_type;
    std::optional<double> vehicle_width;
    double zone_d_max = 0.2, zone_size = 1.0;
    std::string corridors = "zone";
    bool ignore_allowed_deviation = false;
  };
  auto o = std::make_shared<Options>();
  sub->add_option("project", o->project, "Project file (.json)")->required();
  sub->add_option("layout", o->layout, "LIF file (.json): LIF 1.0.0 or the LIF 2 draft")->required();
  sub->add_option("-o,--output", o->out, "Write the project with the layout's routes here (may be PROJECT itself)")
      ->required();
  auto* layout_opt = sub->add_option("--layout", o->layout_id,
                                     "A layoutId: it and every other layout of its level, when the file has several");
  sub->add_option("--level", o->level, "A layoutLevelId: every layout of that level, joined into one site")
      ->excludes(layout_opt);
  sub->add_option("--vehicle-type", o->vehicle_type,
                  "Whose edge properties (speed, trajectory, corridor, allowed deviation), when edges name several: a "
                  "vehicleTypeId, or the part of one after or before its '.' (manufacturer.seriesName) when that "
                  "names one type");
  sub->add_option("--vehicle-width", o->vehicle_width,
                  "The robot's width, m: a corridor given for the robot's contour leaves d_max = the narrower "
                  "side less half of it")
      ->check(CLI::Range(0.01, 100.0));
  sub->add_option("--zone-d-max", o->zone_d_max, "d_max of the pick-and-place zone at each station, m")
      ->check(CLI::Range(0.001, 100.0))
      ->capture_default_str();
  sub->add_option("--zone-size", o->zone_size, "Side of the square zone around each station, m")
      ->check(CLI::Range(0.01, 1000.0))
      ->capture_default_str();
  sub->add_option("--corridors", o->corridors,
                  "What a corridor becomes: zone (a d_max region along its edge, what it leaves the robot on its "
                  "narrower side) or area (a free-navigation area: the band it allows, driven freely; "
                  "docs/model.md, Free navigation)")
      ->check(CLI::IsMember({"zone", "area"}))
      ->capture_default_str();
  sub->add_flag("--ignore-allowed-deviation", o->ignore_allowed_deviation,
                "A node's or edge's allowedDeviationXY sets no d_max zone (by default: an ellipse around the node, "
                "a band along the edge, d_max its semi-minor axis)");
  add_command(app, sub, [o]() {
    base::allow_in_place(o->project);                  // -o may be the project itself (documented)
    auto loaded = load_project_reporting(o->project);  // first: a bad project fails before the import
    imports::LayoutImportOptions lo;
    lo.layout_id = o->layout_id;
    lo.level = o->level;
    lo.vehicle_type = o->vehicle_type;
    lo.vehicle_width = o->vehicle_width;
    lo.zone_d_max = o->zone_d_max;
    lo.zone_size = o->zone_size;
    lo.corridors_as_areas = o->corridors == "area";
    lo.ignore_allowed_deviation = o->ignore_allowed_deviation;
    const auto imported = jobs::import_layout(loaded.project, o->layout, lo);
    const project::Project& p = imported.project;
    const imports::ImportedLayout& layout = imported.layout;
    project::save_project(p, o->out);
    std::cout << o->out << ": layout " << layout.layout_id
              << (layout.level.empty() ? "" : " (level " + layout.level + ")")
              << (layout.vehicle_type.empty() ? "" : " (vehicle type " + layout.vehicle_type + ")") << ", "
              << p.trajectories.size() << " routes, " << layout.zones.size() << " station zones"
              << (layout.corridors.empty() ? "" : ", " + std::to_string(layout.corridors.size()) + " corridor zones")
              << (layout.areas.empty() ? "" : ", " + std::to_string(layout.areas.size()) + " corridor areas")
              << (layout.deviations.empty() ? ""
                                            : ", " + std::to_string(layout.deviations.size()) + " allowed-deviation zones")
              << "\n";
    for (const auto& t : p.trajectories) {
      const double length = model::route_length(t);
      std::cout << base::format("  %-40s %8.2f m%s", ("\"" + t.name + "\"").c_str(), length,
                                t.closed ? ", closed" : "");
      if (t.cruise_speed) std::cout << base::format(", %.2f m/s", *t.cruise_speed);
      std::cout << "\n";
    }
    for (const auto& n : layout.notes) std::cout << "note: " << n << "\n";
    return exit_ok;
  });
}

}  // namespace waymark::app
