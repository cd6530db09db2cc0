#include "core/jobs/imports.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/base/error.hpp"
#include "core/base/input_files.hpp"

namespace waymark::jobs {

FloorplanImport import_floorplan(const project::Project& p, const std::filesystem::path& file,
                                 const imports::FloorplanImportOptions& options,
                                 const std::filesystem::path& project_file, bool forbid_occupied,
                                 const base::CancelToken* cancel, const base::ProgressFn& progress, bool add) {
  FloorplanImport out{p, 0, {}, {}};
  auto imported = imports::import_floorplan(file, options, cancel, progress);
  out.sight = imported.sight;
  out.free = imported.free;
  out.forbidden = apply_floorplan(out.project, std::move(imported), project_file, forbid_occupied, add);
  return out;
}

std::size_t apply_floorplan(project::Project& p, imports::ImportedFloorplan imported,
                            const std::filesystem::path& project_file, bool forbid_occupied, bool add) {
  std::size_t added = 0;
  if (forbid_occupied) {
    if (imported.occupied.empty())
      throw Error(imported.plan.path + ": --forbid-occupied: the plan has no occupied cells (a ROS map has)");
    added = imported.occupied.size();
    for (auto& rect : imported.occupied) p.mounting.forbidden.push_back(std::move(rect));
  }
  if (add && p.floorplan) {
    auto& plan = *p.floorplan;
    if (imported.plan.kind == project::FloorplanKind::raster)
      throw Error(imported.plan.path +
                  ": an image is a plan of its own (its pixels are drawn): replace the floor "
                  "plan with it, or add a drawing");
    const std::string file = std::filesystem::path(imported.plan.path).filename().string();
    for (auto& layer : imported.plan.layers) {
      std::string name = file + ": " + layer.name;
      for (int k = 2;
           std::any_of(plan.layers.begin(), plan.layers.end(), [&](const auto& l) { return l.name == name; }); ++k)
        name = file + ": " + layer.name + " (" + std::to_string(k) + ")";
      layer.name = std::move(name);
      plan.layers.push_back(std::move(layer));
    }
    plan.notes.push_back("layers added from " + file + " (its outlines are kept; the plan's file stays " +
                         std::filesystem::path(plan.path).filename().string() + ")");
    return added;
  }
  imports::attach_floorplan(p, std::move(imported.plan), project_file);
  return added;
}

std::size_t areas_from_layers(project::Project& p, const std::vector<std::string>& layers) {
  if (layers.empty()) return 0;
  if (!p.floorplan) throw Error("--area-layers: the project has no floor plan");
  std::size_t added = 0;
  for (const auto& name : layers) {
    const auto& plan_layers = p.floorplan->layers;
    const auto layer =
        std::find_if(plan_layers.begin(), plan_layers.end(), [&](const auto& l) { return l.name == name; });
    if (layer == plan_layers.end())
      throw Error(p.floorplan->path + ": --area-layers: no layer \"" + name + "\" (the plan has " +
                  std::to_string(plan_layers.size()) + " layers; --list-layers prints them)");
    int k = 0;
    for (const auto& outline : layer->outlines) {
      if (outline.size() < 4 || (outline.front() - outline.back()).norm() > 1e-9) continue;  // open: a line
      model::Area a;
      a.outline.assign(outline.begin(), outline.end() - 1);
      if (!(model::polygon_area(a.outline) > 1e-6)) continue;
      do a.name = name + " " + std::to_string(++k);
      while (std::any_of(p.areas.begin(), p.areas.end(), [&](const model::Area& b) { return b.name == a.name; }));
      p.areas.push_back(std::move(a));
      ++added;
    }
    if (k == 0)
      throw Error(p.floorplan->path + ": --area-layers: layer \"" + name +
                  "\" has no closed outline to drive in (an area needs a closed polygon)");
  }
  return added;
}

std::size_t areas_from_free(project::Project& p, const std::vector<imports::FreeRegion>& free, const std::string& name,
                            const std::string& file) {
  if (free.empty())
    throw Error(file + ": --area-from-free: no free part of at least 1 m^2 (a ROS map's free cells: check negate and "
                       "free_thresh; other plans have none)");
  for (size_t k = 0; k < free.size(); ++k) {
    model::Area a;
    a.name = free.size() == 1 ? name : name + " " + std::to_string(k + 1);
    a.outline = free[k].outline;
    a.holes = free[k].holes;
    p.put_area(std::move(a));
  }
  return free.size();
}

LayoutImport import_layout(const project::Project& p, const std::filesystem::path& file,
                           const imports::LayoutImportOptions& options) {
  imports::LayoutImportOptions o = options;
  o.robot_radius = p.robot.radius;
  LayoutImport out{p, imports::import_lif(file, o)};
  imports::apply_layout(out.project, out.layout);
  return out;
}

imports::AsBuiltReport check_as_built(const project::Project& p, const std::filesystem::path& survey, double tolerance,
                                      const std::string& family) {
  constexpr std::uintmax_t max_survey_bytes = 64u << 20;  // a million markers in a CSV is 40 MB
  std::error_code ec;
  const auto status = std::filesystem::status(survey, ec);
  if (!std::filesystem::exists(status)) throw Error(survey.string() + ": no such survey");
  if (!std::filesystem::is_regular_file(status))
    throw Error(survey.string() + ": not a regular file (a folder, device, pipe or socket); give the survey CSV");
  const auto size = std::filesystem::file_size(survey, ec);
  if (ec) throw Error(survey.string() + ": cannot read the survey: " + ec.message());
  if (size > max_survey_bytes)
    throw Error(survey.string() + ": " + std::to_string(size >> 20) + " MiB, more than the 64 MiB a survey may be");
  base::note_input(survey);
  std::ifstream in(survey, std::ios::binary);
  if (!in) throw Error(survey.string() + ": cannot open the survey");
  std::stringstream text;
  text << in.rdbuf();
  return imports::check_as_built(p, imports::parse_survey_csv(text.str(), survey.string()), tolerance, family);
}

}  // namespace waymark::jobs
