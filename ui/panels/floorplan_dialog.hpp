#pragma once
// File > Import floor plan: the dialog's fields and its tasks (floorplan_dialog.cpp). The DXF's layer list
// and the import itself run as tasks; the import's outcome is applied on the UI thread as one undo step.
#include <array>
#include <map>
#include <optional>
#include <string>

#include "core/imports/floorplan_import.hpp"
#include "core/session/tasks.hpp"

namespace waymark::panels {

struct FloorplanDialog {
  bool open = false;
  char path[1024] = {};
  int units = 0;  // index into {"auto", "mm", "cm", "m", "inch"}; auto: a DXF's $INSUNITS, else m
  double origin[2] = {0, 0}, rotation_deg = 0, opacity = 0.5;
  // DXF: its layers with their entity counts (scanned as a task when the path changes), and which of them
  // the import reads.
  std::string layers_of;
  session::Task<std::map<std::string, int>> layer_scan;
  std::map<std::string, int> layer_counts;
  std::map<std::string, bool> layer_on;
  bool own_cut = false;
  double cut_height = 1.2;
  bool forbid_occupied = false;                          // ROS maps: occupied cells become forbidden zones
  double pixels[4] = {0, 0, 100, 0}, distance_m = 10.0;  // raster plans: two pixels and their distance
  int next_pixel = 0;                                    // the preview's next click sets pixel 1 (0) or pixel 2 (1)
  std::string error;
  session::Task<imports::ImportedFloorplan> running;
  // A plan read while the project has one already: held until the user says add or replace.
  std::optional<imports::ImportedFloorplan> pending;
};

}  // namespace waymark::panels
