#include <imgui.h>

#include <cmath>
#include <numbers>

#include "core/base/error.hpp"
#include "core/model/robot_profile.hpp"
#include "ui/panels/panels.hpp"

namespace waymark::panels {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

// Applies `p` when it passes the core's validation; otherwise keeps the reason and changes nothing,
// so the project never holds a profile the analysis would reject.
void apply(editor::EditorState& s, const project::Project& next, const char* what) {
  try {
    model::validate(next.robot);
    if (!(next.p_min > 0.0 && next.p_min < 1.0)) throw Error("p_min must lie in (0, 1)");
    if (!(next.d_max > 0.0)) throw Error("d_max must be positive");
    s.profile_error.clear();
    s.doc.edit(
        what, [&](project::Project& p) { p = next; }, std::string("profile:") + what);
  } catch (const std::exception& e) {
    s.profile_error = e.what();
  }
  if (!ImGui::IsItemActive()) s.doc.end_merge();
}

bool section_gives_episodes(const project::Project& p) { return p.montecarlo && p.montecarlo->episodes_given; }

bool field(const char* label, double& v, const char* fmt, double scale = 1.0) {
  double shown = v / scale;
  if (!ImGui::InputDouble(label, &shown, 0, 0, fmt)) return false;
  v = shown * scale;
  return true;
}

// What the Monte Carlo check must show against p_min, and how long it runs; both are the project's
// ("montecarlo" section), so they travel with the file and undo like any edit.
void montecarlo_choices(editor::EditorState& s, project::Project next) {
  montecarlo::Section section = next.montecarlo.value_or(montecarlo::Section{});
  auto& mc = section.settings;
  const char* guarantees[] = {"steps: p_MC (000)", "whole runs: p_run"};
  int g = mc.guarantee == montecarlo::Guarantee::run ? 1 : 0;
  if (ImGui::Combo("guarantee", &g, guarantees, 2)) {
    mc.guarantee = g == 1 ? montecarlo::Guarantee::run : montecarlo::Guarantee::steps;
    next.montecarlo = section;
    apply(s, next, "guarantee");
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "steps: the share of (episode, step) pairs inside d_max must meet p_min (the papers).\n"
        "whole runs: the share of episodes never outside d_max must meet p_min (stricter).");
  const char* runs[] = {"auto: until decided", "1000", "10000"};
  const std::int64_t fixed[] = {0, 1000, 10000};
  int k = !section_gives_episodes(next) || mc.until_decided ? 0 : mc.episodes >= 10000 ? 2 : 1;
  if (ImGui::Combo("Monte Carlo episodes", &k, runs, 3)) {
    mc.until_decided = k == 0;
    mc.episodes = k == 0 ? montecarlo::default_max_episodes : fixed[k];
    section.episodes_given = true;
    next.montecarlo = section;
    apply(s, next, "Monte Carlo episodes");
  }
}

}  // namespace

void draw_robot_profile(editor::EditorState& s) {
  project::Project next = s.doc.project();
  auto& r = next.robot;
  ImGui::PushItemWidth(-150 * s.ui_scale);
  const char* sensors[] = {"range", "bearing", "range_bearing"};
  int sensor = static_cast<int>(next.sensor);
  if (ImGui::Combo("Sensor", &sensor, sensors, 3)) {
    next.sensor = static_cast<model::SensorType>(sensor);
    apply(s, next, "Sensor");
  }
  if (field("p_min", next.p_min, "%.4f")) apply(s, next, "p_min");
  montecarlo_choices(s, next);
  if (field("d_max m (global)", next.d_max, "%.3f")) apply(s, next, "d_max");
  ImGui::Separator();
  if (field("sigma_v m/s", r.sigma_v, "%.4f")) apply(s, next, "sigma_v");
  if (field("sigma_omega rad/s", r.sigma_omega, "%.4f")) apply(s, next, "sigma_omega");
  if (field("sigma_r m", r.sigma_r, "%.4f")) apply(s, next, "sigma_r");
  if (field("sigma_b deg", r.sigma_b, "%.3f", deg)) apply(s, next, "sigma_b");
  if (field("fov m", r.fov, "%.3f")) apply(s, next, "fov");
  if (field("cruise speed m/s", r.cruise_speed, "%.3f")) apply(s, next, "cruise speed");
  if (field("dt s", r.dt, "%.3f")) apply(s, next, "dt");
  ImGui::Separator();
  ImGui::TextDisabled("fov of a camera looking up at the ceiling");
  ImGui::InputDouble("ceiling height m", &s.ceiling_height, 0, 0, "%.2f");
  ImGui::InputDouble("camera height m", &s.camera_height, 0, 0, "%.2f");
  ImGui::InputDouble("opening angle deg", &s.opening_angle_deg, 0, 0, "%.1f");
  if (ImGui::Button("Set fov from the camera")) {
    try {
      r.fov = model::ceiling_camera_fov(s.ceiling_height, s.camera_height, s.opening_angle_deg * deg);
      apply(s, next, "fov");
      s.doc.end_merge();
    } catch (const std::exception& e) {
      s.profile_error = e.what();
    }
  }
  if (!s.profile_error.empty()) ImGui::TextColored(ImVec4(0.85f, 0.1f, 0.1f, 1), "%s", s.profile_error.c_str());
  ImGui::PopItemWidth();
}

}  // namespace waymark::panels
