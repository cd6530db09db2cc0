// File > Export plan: the same use case as `waymark export` (jobs::run_export), written as a task.
#include "ui/panels/export_dialog.hpp"

#include <imgui.h>

#include <algorithm>
#include <array>

#include "core/base/today.hpp"
#include "core/installation/marker_codes.hpp"
#include "core/jobs/export.hpp"
#include "ui/panels/dialog.hpp"

namespace waymark::panels {
namespace {

// The dialog's formats: the exporter's, then the configuration export.
struct DialogFormat {
  const char* name;
  const char* extension;
};
const std::vector<DialogFormat>& dialog_formats() {
  static const std::vector<DialogFormat> all = [] {
    std::vector<DialogFormat> v;
    for (const auto& f : exports::export_formats) v.push_back({f.name, f.extension});
    v.push_back({"config", ".config.json"});
    return v;
  }();
  return all;
}
constexpr std::array<const char*, 2> papers = {"A4", "A3"};

}  // namespace

void start_export(EditorState& s) {
  auto& d = s.exporter;
  jobs::ExportRequest r;
  r.format = dialog_formats()[static_cast<size_t>(d.format)].name;
  r.out = d.path;
  r.project_file = project_file(s);
  const auto families = installation::marker_family_names();
  if (d.family >= 0 && d.family < static_cast<int>(families.size())) r.family = families[d.family];
  r.paper = papers[static_cast<size_t>(d.paper)];
  r.scale = d.scale;
  r.fov = d.fov;
  r.millimetres = d.millimetres;
  r.excel = d.excel;
  r.decimal_comma = d.decimal_comma;
  r.today = base::today_utc();
  // What is on screen when it belongs to this revision (issue 21: the PDF said "not computed"); else the
  // export computes the analysis and reports the run recorded in the file.
  if (s.live.results() && s.live.results()->revision == s.doc.revision()) {
    r.analysis = s.live.results()->analysis;
    if (s.live.results()->montecarlo) r.montecarlo = s.live.results()->montecarlo->summary();
  }
  d.running = s.tasks.run<exports::ExportReport>(
      "writing " + r.out.filename().string(),
      [p = s.doc.project(), r](const base::CancelToken&, const base::ProgressFn&) { return jobs::run_export(p, r); });
  d.error.clear();
  d.done.clear();
}

void draw_export_plan(EditorState& s) {
  auto& d = s.exporter;
  if (d.running && d.running.done()) {
    try {
      const auto rep = d.running.take();
      d.done = "wrote " + rep.path.string();
      for (const auto& c : rep.companions) d.done += "\nwrote " + c.string();
      for (const auto& n : rep.notes) d.done += "\nnote: " + n;
      notify(s, "wrote " + rep.path.string());
    } catch (const std::exception& e) {
      d.error = e.what();
    }
  }
  if (!begin_dialog("Export plan", d.open)) return;
  const float ui = s.ui_scale;
  ImGui::PushItemWidth(360 * ui);
  const bool busy = static_cast<bool>(d.running);
  ImGui::BeginDisabled(busy);
  int f = d.format;
  const auto& formats = dialog_formats();
  std::vector<const char*> format_names;
  for (const auto& fm : formats) format_names.push_back(fm.name);
  if (ImGui::Combo("Format", &f, format_names.data(), static_cast<int>(format_names.size()))) {
    // Keep the name, follow the format's extension.
    std::filesystem::path p = d.path[0] ? d.path : (project_file(s).parent_path() / project_file(s).stem()).string();
    std::string stem = p.string();
    const std::string old_ext = formats[static_cast<size_t>(d.format)].extension;
    if (stem.size() > old_ext.size() && stem.ends_with(old_ext)) stem.resize(stem.size() - old_ext.size());
    d.format = f;
    std::snprintf(d.path, sizeof d.path, "%s%s", stem.c_str(), formats[static_cast<size_t>(f)].extension);
  }
  if (d.path[0] == 0) {
    const auto p = project_file(s);
    std::snprintf(d.path, sizeof d.path, "%s%s", (p.parent_path() / p.stem()).string().c_str(),
                  formats[static_cast<size_t>(d.format)].extension);
  }
  file_field(s, d.open, d.path, "Export to", true);
  static const auto families = installation::marker_family_names();
  std::vector<const char*> names{"automatic"};
  for (const auto& n : families) names.push_back(n.c_str());
  int choice = d.family + 1;  // 0: automatic
  ImGui::Combo("Marker codes", &choice, names.data(), static_cast<int>(names.size()));
  d.family = choice - 1;
  const std::string fmt = formats[static_cast<size_t>(d.format)].name;
  if (fmt == "tags-pdf") ImGui::Combo("Paper (portrait)", &d.paper, papers.data(), static_cast<int>(papers.size()));
  if (fmt == "svg" || fmt == "pdf") {
    ImGui::Combo("Paper", &d.paper, papers.data(), static_cast<int>(papers.size()));
    ImGui::InputInt("Scale 1:N (0: fit)", &d.scale, 50, 100);
    d.scale = std::max(0, d.scale);
  }
  if (fmt == "svg" || fmt == "pdf" || fmt == "dxf") ImGui::Checkbox("Fields of view", &d.fov);
  if (fmt == "dxf") ImGui::Checkbox("Millimetres (plots at 1:100 in CAD)", &d.millimetres);
  if (fmt == "csv") {
    ImGui::Checkbox("For Excel (byte order mark)", &d.excel);
    ImGui::Checkbox("Decimal comma and ';'", &d.decimal_comma);
  }
  ImGui::EndDisabled();
  ImGui::PopItemWidth();
  error_line(d.error);
  if (!d.done.empty()) ImGui::TextColored(ImVec4(0.1f, 0.5f, 0.2f, 1), "%s", d.done.c_str());
  if (busy) {
    ImGui::ProgressBar(-1.0f * static_cast<float>(ImGui::GetTime()), ImVec2(360 * ui, 0), "writing");
  } else if (ImGui::Button("Export")) {
    start_export(s);
  }
  close_and_end(d.open, busy);
}

}  // namespace waymark::panels
