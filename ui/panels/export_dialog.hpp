#pragma once
// File > Export plan: every format of jobs::run_export, written as a task (export_dialog.cpp).
#include <string>

#include "core/exports/export_plan.hpp"
#include "core/session/tasks.hpp"

namespace waymark::panels {

struct ExportDialog {
  bool open = false;
  char path[1024] = {};
  int format = 0;                         // index into the dialog's formats (exports' and "config")
  int family = -1, paper = 0, scale = 0;  // family -1: automatic (installation::default_marker_family)
  bool fov = false, millimetres = false, excel = false, decimal_comma = false;
  std::string error, done;
  session::Task<exports::ExportReport> running;
};

}  // namespace waymark::panels
