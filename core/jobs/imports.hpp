#pragma once
// Imports and the as-built check, the use cases every front end calls: each reads its file, applies it to a
// copy of the project and hands the copy back, so that a failed import leaves the project as it was.
#include <filesystem>
#include <string>

#include "core/base/cancel.hpp"
#include "core/base/progress.hpp"
#include "core/imports/asbuilt.hpp"
#include "core/imports/floorplan_import.hpp"
#include "core/imports/lif_import.hpp"
#include "core/project/project.hpp"

namespace waymark::jobs {

struct FloorplanImport {
  project::Project project;        // with the plan, its path relative to the project file
  std::size_t forbidden = 0;       // occupied cells made forbidden mounting zones
  std::vector<std::string> sight;  // per layer, whether it occludes and why (imports::decide_sight)
  std::vector<imports::FreeRegion> free;  // a ROS map's free parts, when the options ask for them
};

// Puts an imported plan into `p`, its path relative to `project_file`; with `forbid_occupied` a ROS map's
// occupied cells become forbidden mounting zones (an error for a plan without any, `p` then untouched).
// With `add` and a plan already there, the new plan's layers join the first's (named "FILE: LAYER"; the
// first's file, placement and picture stay) instead of replacing it. Returns how many zones it added.
std::size_t apply_floorplan(project::Project& p, imports::ImportedFloorplan imported,
                            const std::filesystem::path& project_file, bool forbid_occupied, bool add = false);
// Reads `file` and applies it to a copy of `p`.
FloorplanImport import_floorplan(const project::Project& p, const std::filesystem::path& file,
                                 const imports::FloorplanImportOptions& options,
                                 const std::filesystem::path& project_file, bool forbid_occupied,
                                 const base::CancelToken* cancel = nullptr, const base::ProgressFn& progress = {},
                                 bool add = false);

// Free-navigation areas from a plan's layers (docs/model.md, Free navigation): each closed outline of each
// named layer of p's floor plan becomes an area with the defaults, named "LAYER K" (K from 1; a name another
// area has gets the next number). Throws waymark::Error naming the layer when the plan has no such layer or
// it holds no closed outline. Returns how many it added.
std::size_t areas_from_layers(project::Project& p, const std::vector<std::string>& layers);

// Free-navigation areas from a ROS map's free parts (FloorplanImport::free): the one part is the area NAME, several
// are NAME 1, NAME 2, ... largest first; an area of that name is replaced. Throws waymark::Error naming `file`
// when there is no part. Returns how many it made.
std::size_t areas_from_free(project::Project& p, const std::vector<imports::FreeRegion>& free, const std::string& name,
                            const std::string& file);

struct LayoutImport {
  project::Project project;  // the layout's routes and station zones in place of the project's routes
  imports::ImportedLayout layout;
};
LayoutImport import_layout(const project::Project& p, const std::filesystem::path& file,
                           const imports::LayoutImportOptions& options);

// Reads the survey (CSV, at most 64 MiB) and compares it with the plan.
imports::AsBuiltReport check_as_built(const project::Project& p, const std::filesystem::path& survey, double tolerance,
                                      const std::string& family);

}  // namespace waymark::jobs
