#pragma once
// File > Import layout: a VDMA LIF file's routes and stations, read as a task (layout_dialog.cpp).
#include <string>

#include "core/imports/lif_import.hpp"
#include "core/session/tasks.hpp"

namespace waymark::panels {

struct LayoutDialog {
  bool open = false;
  char path[1024] = {};
  char layout_id[128] = {}, level[128] = {}, vehicle_type[128] = {};  // empty: the file's only one
  double zone_d_max = 0.2, zone_size = 1.0;
  double vehicle_width = 0.0;  // m; 0: unknown
  std::string error;
  session::Task<imports::ImportedLayout> running;
};

}  // namespace waymark::panels
