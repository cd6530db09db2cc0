// The facility workflow on the command line:
//   waymark import-floorplan PROJECT FILE [--units mm] [--origin x,y] [--rotation deg] [--pixels x1,y1,x2,y2
//                            --distance m] [--opacity a] [--cut-height m] [--up auto|y|z] -o OUT
//   waymark asbuilt PROJECT SURVEY.csv [--tolerance m] [--json OUT] [-o AS_BUILT_PROJECT]
// All the work is in core/jobs (imports.hpp) and core/imports; this file parses options and prints.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "app/progress.hpp"
#include "core/base/error.hpp"
#include "core/base/input_files.hpp"
#include "core/base/progress.hpp"
#include "core/imports/floorplan_import.hpp"
#include "core/jobs/imports.hpp"

namespace waymark::app {
namespace {

std::vector<double> numbers(const std::string& s, size_t n, const char* what) {
  std::vector<double> v;
  std::stringstream in(s);
  std::string part;
  while (std::getline(in, part, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(part, &used));
      if (used != part.size() || !std::isfinite(v.back())) throw std::invalid_argument(part);
    } catch (const std::logic_error&) {
      throw Error(std::string(what) + ": \"" + s + "\" is not " + std::to_string(n) + " comma-separated numbers");
    }
  }
  if (v.size() != n) throw Error(std::string(what) + ": expected " + std::to_string(n) + " numbers, got \"" + s + "\"");
  return v;
}

struct ImportFloorplanArgs {
  std::string project, file, out, units = "auto", origin, pixels, up = "auto";
  std::vector<std::string> layers, layer_heights, area_layers;
  std::string area_from_free;
  std::string occluder_height = "full";
  bool list_layers = false;
  double rotation = 0.0, opacity = 0.5;
  std::optional<double> distance, cut_height;
  bool quiet = false, forbid_occupied = false, add = false;
};

void add_import_floorplan_options(CLI::App* sub, ImportFloorplanArgs& a) {
  sub->add_option("project", a.project, "Project file (.json)")->required();
  sub->add_option("file", a.file,
                  "Floor plan: a model assimp reads (DXF: LINE, POLYLINE, 3DFACE, INSERT; no "
                  "arcs, circles or text), an image (PNG, JPG) or a ROS map (map_server YAML with its PGM/PNG)")
      ->required();
  // Required unless --list-layers only looks (checked when it runs).
  sub->add_option("-o,--output", a.out, "Write the project with the floor plan here (may be PROJECT itself)");
  sub->add_option("--units", a.units, "Model units: mm, cm, m, inch, ft; auto: a DXF's $INSUNITS, else m")
      ->capture_default_str();
  sub->add_option("--layers", a.layers,
                  "DXF: the layers to read, comma-separated (default all; of a Waymark DXF its FLOORPLAN)")
      ->delimiter(',');
  sub->add_option("--layer-height", a.layer_heights,
                  "Line of sight: LAYER=H (metres), LAYER=full or LAYER=none, repeatable; default: a layer named "
                  "like a wall blocks at full height, a 3-D model's cut walls too, the others block nothing");
  sub->add_option("--occluder-height", a.occluder_height,
                  "Line of sight: how high a ROS map's occupied cells stand: H (metres), full or none")
      ->capture_default_str();
  sub->add_flag("--list-layers", a.list_layers, "DXF: print its layers with their entity counts and stop");
  sub->add_option("--origin", a.origin, "World position x,y (m) of the plan's origin (images: of the first pixel)");
  sub->add_option("--rotation", a.rotation, "Rotation, degrees counter-clockwise")
      ->check(CLI::Range(-3600.0, 3600.0))
      ->capture_default_str();
  sub->add_option("--opacity", a.opacity, "Opacity of the layer, 0..1")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--up", a.up, "Vertical axis of a 3-D model: auto, y or z")->capture_default_str();
  sub->add_option("--cut-height", a.cut_height, "Height above the model's floor where walls are cut, m")
      ->check(CLI::Range(0.0, 1000.0));
  sub->add_option("--pixels", a.pixels, "Images: two pixels x1,y1,x2,y2 whose real distance is --distance");
  sub->add_option("--distance", a.distance, "Images: the real distance between the two pixels, m")
      ->check(CLI::Range(1e-6, 1e5));
  sub->add_option("--area-from-free", a.area_from_free,
                  "ROS maps: the free cells become the free-navigation area NAME (each connected part of 1 m^2 or more "
                  "one area, NAME 1, NAME 2, ... largest first; the robot keeps robot.radius from every obstacle)");
  sub->add_option("--area-layers", a.area_layers,
                  "Free navigation: each closed outline of these layers becomes an area robots drive freely in, "
                  "comma-separated (docs/model.md, Free navigation)")
      ->delimiter(',');
  sub->add_flag("--forbid-occupied", a.forbid_occupied,
                "ROS maps: the occupied cells become areas where no marker may be mounted");
  sub->add_flag("--add", a.add,
                "Add the plan's layers to the project's floor plan (named FILE: LAYER) instead of replacing it");
  sub->add_flag("-q,--quiet", a.quiet, "No progress on stderr");
}

int list_dxf_layers(const std::string& file) {
  const auto kind = imports::floorplan_file_kind(file);
  std::string ext = std::filesystem::path(file).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (kind != imports::FloorplanFileKind::model || ext != ".dxf")
    throw Error(file + ": --list-layers lists a DXF's layers; this is " +
                (kind == imports::FloorplanFileKind::ros_map ? std::string("a ROS map")
                 : kind == imports::FloorplanFileKind::raster ? std::string("an image")
                                                              : "not a DXF (\"" + ext + "\")") +
                ", which imports as one layer: there are no layers to choose");
  const auto hidden = imports::dxf_hidden_layers(file);
  for (const auto& [name, count] : imports::dxf_layer_counts(file)) {
    const auto h = hidden.find(name);
    std::cout << name << "\t" << count << (h == hidden.end() ? "" : "\t" + h->second) << "\n";
  }
  return exit_ok;
}

imports::FloorplanImportOptions floorplan_import_options(const ImportFloorplanArgs& a) {
  imports::FloorplanImportOptions io_opts;
  io_opts.units = a.units;
  io_opts.layers = a.layers;
  if (!a.origin.empty()) {
    const auto v = numbers(a.origin, 2, "--origin");
    io_opts.origin = {v[0], v[1]};
  }
  for (const auto& lh : a.layer_heights) {
    const auto eq = lh.find('=');
    if (eq == std::string::npos || eq == 0)
      throw Error("--layer-height " + lh + ": expected LAYER=H, LAYER=full or LAYER=none");
    io_opts.layer_heights[lh.substr(0, eq)] = lh.substr(eq + 1);
  }
  io_opts.occluder_height = a.occluder_height;
  io_opts.rotation_deg = a.rotation;
  io_opts.opacity = a.opacity;
  io_opts.up = a.up;
  io_opts.cut_height = a.cut_height;
  if (!a.pixels.empty()) {
    const auto v = numbers(a.pixels, 4, "--pixels");
    io_opts.pixels = Eigen::Vector4d(v[0], v[1], v[2], v[3]);
  }
  io_opts.distance_m = a.distance;
  io_opts.occupied_areas = a.forbid_occupied;
  io_opts.free_regions = !a.area_from_free.empty();
  return io_opts;
}

void print_floorplan_summary(const std::string& out, const project::Floorplan& plan,
                             const std::vector<std::string>& sight) {
  std::cout << out << ": floor plan " << plan.path << ", " << plan.outline_count() << " outlines, "
            << plan.point_count() << " points";
  if (plan.ceiling_height) std::cout << ", ceiling " << *plan.ceiling_height << " m";
  std::cout << "\n";
  for (const auto& line : sight) std::cout << line << "\n";
  for (const auto& n : plan.notes) std::cout << "note: " << n << "\n";
}

int run_import_floorplan(const ImportFloorplanArgs& a) {
  if (a.list_layers) return list_dxf_layers(a.file);
  if (a.out.empty()) {
    std::cerr << "waymark import-floorplan: -o,--output is required (only --list-layers goes without)\n";
    return exit_usage;
  }
  base::allow_in_place(a.project);                  // -o may be the project itself (documented)
  auto loaded = load_project_reporting(a.project);  // first: a bad project fails before the import
  const auto io_opts = floorplan_import_options(a);
  // A bar on a terminal, plain lines in a log; cleared (its destructor) before any error is printed.
  ProgressLine line;
  base::ProgressFn progress;
  if (!a.quiet) progress = [&line](const base::Progress& p) { line(p); };
  InterruptToCancel interrupt;
  const auto imported = jobs::import_floorplan(loaded.project, a.file, io_opts, a.out, a.forbid_occupied,
                                               interrupt.token(), progress, a.add);
  line.finish();
  project::Project p = imported.project;
  if (!a.area_from_free.empty()) {
    const std::size_t made = jobs::areas_from_free(p, imported.free, a.area_from_free, a.file);
    std::cout << a.out << ": " << made << (made == 1 ? " free-navigation area" : " free-navigation areas")
              << " from the map's free cells\n";
  }
  const std::size_t areas = jobs::areas_from_layers(p, a.area_layers);
  if (areas > 0)
    std::cout << a.out << ": " << areas << " free-navigation areas from " << a.area_layers.size()
              << (a.area_layers.size() == 1 ? " layer\n" : " layers\n");
  if (a.forbid_occupied) std::cout << a.out << ": " << imported.forbidden << " occupied areas forbidden for mounting\n";
  project::save_project(p, a.out);
  print_floorplan_summary(a.out, *p.floorplan, imported.sight);
  return exit_ok;
}

void register_import_floorplan(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "import-floorplan",
      "Import a floor plan (DXF, IFC, OBJ, glTF, STL, PLY, ...; PNG/JPG; ROS map YAML) into a project");
  auto a = std::make_shared<ImportFloorplanArgs>();
  add_import_floorplan_options(sub, *a);
  add_command(app, sub, [a]() { return run_import_floorplan(*a); });
}

struct AsBuiltArgs {
  std::string project, survey, json_out, out, family;
  double tolerance = 0.10;
};

void add_asbuilt_options(CLI::App* sub, AsBuiltArgs& a) {
  sub->add_option("project", a.project, "Project file (.json)")->required();
  sub->add_option("survey", a.survey,
                  "Surveyed positions: CSV with marker_id (or id) and/or code, and x_m, y_m (or x, y; x_mm, y_mm)")
      ->required();
  sub->add_option("--tolerance", a.tolerance, "A marker further than this from its plan position is moved, m")
      ->check(CLI::Range(1e-6, 1000.0))
      ->capture_default_str();
  sub->add_option("--json", a.json_out, "Write the comparison (waymark-asbuilt 1) here; '-' for stdout");
  sub->add_option("--family", a.family, "The marker codes' family (default: the project's code table)");
  sub->footer(
      "Rows match planned markers by id, else by their code column. Exit status: 0 as built the guarantee "
      "holds; 6 a marker carries a code not its own (swapped or wrong); 7 one code is on two markers; 8 a marker "
      "not in the plan carries a planned code; 3 the guarantee fails as built; 1 bad input.");
  sub->add_option("-o,--output", a.out, "Write the project with the as-built positions here");
}

void save_as_built(const AsBuiltArgs& a, const imports::AsBuiltReport& r) {
  // A survey that matches no planned marker is the wrong file, not a site with none installed: writing
  // it would remove every marker (issue 19).
  const bool none_matched =
      !r.markers.empty() && std::none_of(r.markers.begin(), r.markers.end(), [](const auto& m) { return m.surveyed; });
  if (none_matched)
    throw Error(a.survey + ": none of its " + std::to_string(r.surveyed) + " ids is a marker of " + a.project +
                " (wrong survey?); " + a.out + " not written");
  project::save_project(r.as_built, a.out);
}

std::string code_text(std::optional<int> c) { return c ? std::to_string(*c) : std::string("none"); }

// Each surveyed marker, stray row and code that is not as planned.
void print_survey_findings(const imports::AsBuiltReport& r) {
  for (const auto& m : r.markers) {
    const std::string who = m.id + " (#" + std::to_string(m.number) + ", code " + std::to_string(m.planned_code) + ")";
    if (!m.surveyed) {
      std::cout << who << ": MISSING from the survey\n";
      continue;
    }
    if (m.moved)
      std::printf("%s: MOVED %.3f m (planned %.3f, %.3f; surveyed %.3f, %.3f)\n", who.c_str(), m.displacement,
                  m.planned.x(), m.planned.y(), m.surveyed->x(), m.surveyed->y());
    if (m.code == imports::CodeCheck::swapped || m.code == imports::CodeCheck::wrong)
      std::cout << who << ": carries code " << code_text(m.surveyed_code)
                << (m.code == imports::CodeCheck::swapped ? ", SWAPPED with " + m.code_of
                    : m.code_of.empty()                   ? ", WRONG CODE (none of the plan's)"
                                                          : ", WRONG CODE (" + m.code_of + "'s)")
                << "; counted as not installed\n";
    if (m.by_code) std::cout << who << ": found by its code (the survey names it otherwise)\n";
  }
  for (const auto& s : r.strays) {
    const std::string who = "line " + std::to_string(s.line) + (s.id.empty() ? "" : " (" + s.id + ")");
    if (!s.carries.empty())
      std::printf("%s: STRAY at %.3f, %.3f carries code %s, planned for %s\n", who.c_str(), s.at.x(), s.at.y(),
                  code_text(s.code).c_str(), s.carries.c_str());
    else
      std::cout << who << ": surveyed but not in the plan, ignored\n";
  }
  for (const auto& [c, lines] : r.duplicate_codes) {
    std::cout << "code " << c << ": DUPLICATE on lines";
    for (int l : lines) std::cout << " " << l;
    std::cout << "\n";
  }
}

void print_as_built_guarantee(const imports::AsBuiltReport& r) {
  std::printf("%zu markers, %d moved (> %.3f m), %d missing, %d with a code not theirs\n", r.markers.size(),
              r.moved_count(), r.tolerance, r.missing_count(), r.code_problem_count());
  for (size_t i = 0; i < r.as_built_analysis.trajectories.size(); ++i) {
    const auto& a = r.as_built_analysis.trajectories[i];
    std::printf("trajectory %zu: as built t_max %d of T %d (planned %d): %s\n", i, a.apriori.t_max, a.trajectory.T(),
                r.planned_analysis.trajectories[i].apriori.t_max, project::apriori_word(a.guarantee_holds()));
  }
  for (const auto& f : r.failures) {
    std::printf("trajectory %d: fails first at t %d (x %.2f, y %.2f)", f.trajectory, f.t, f.at.x(), f.at.y());
    if (f.causes.empty()) {
      std::cout << "; no single marker put back mends it\n";
    } else {
      std::cout << "; put back as planned, each of these mends or delays it:";
      for (const auto& c : f.causes) std::cout << " " << c;
      std::cout << "\n";
    }
  }
  std::cout << "guarantee as built: " << project::apriori_word(r.guarantee_holds()) << "\n";
}

int run_asbuilt(const AsBuiltArgs& a) {
  base::allow_in_place(a.project);  // -o may be the project itself (documented)
  claim_outputs({{"-o", a.out}, {"--json", a.json_out}});
  const auto loaded = load_project_reporting(a.project);
  const auto r = jobs::check_as_built(loaded.project, a.survey, a.tolerance, a.family);
  if (!a.json_out.empty()) write_json_output(a.json_out, imports::as_built_json(r));
  if (!a.out.empty()) save_as_built(a, r);
  if (a.json_out != "-") {
    print_survey_findings(r);
    print_as_built_guarantee(r);
  }
  // The identity problems first: a marker read as another misleads the robot even where the guarantee holds.
  if (r.code_problem_count() > 0) return exit_code_mismatch;
  if (!r.duplicate_codes.empty()) return exit_duplicate_code;
  if (r.planned_code_strays() > 0) return exit_stray_code;
  return r.guarantee_holds() ? exit_ok : exit_guarantee;
}

void register_asbuilt(CLI::App& app) {
  auto* sub = app.add_subcommand("asbuilt", "Compare a surveyed as-built CSV with the plan and re-check the guarantee");
  auto a = std::make_shared<AsBuiltArgs>();
  add_asbuilt_options(sub, *a);
  add_command(app, sub, [a]() { return run_asbuilt(*a); });
}

}  // namespace

void register_facility(CLI::App& app) {
  register_import_floorplan(app);
  register_asbuilt(app);
}

}  // namespace waymark::app
