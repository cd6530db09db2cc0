#include <imgui.h>

#include <cmath>
#include <numbers>

#include "core/base/error.hpp"
#include "core/model/hardware_profiles.hpp"
#include "core/model/robot_profile.hpp"
#include "ui/panels/panels.hpp"

namespace waymark::panels {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

// Applies `p` when it passes the core's validation; otherwise keeps the reason and changes nothing,
// so the project never holds a profile the analysis would reject.
void apply(panels::EditorState& s, const project::Project& next, const char* what) {
  try {
    model::validate(next.robot);
    if (!(next.p_min > 0.0 && next.p_min <= project::max_p_min)) throw Error("p_min must lie in (0, 0.99999]");
    if (!(next.d_max > 0.0)) throw Error("d_max must be positive");
    if (next.sensor == model::SensorType::camera_marker && !(next.view().r_max > 0.0))
      throw Error(
          "the camera sees no marker whole: set the ceiling height above the camera, widen the opening "
          "angle or use smaller markers");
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
void montecarlo_choices(panels::EditorState& s, project::Project next) {
  project::MonteCarloSection section = next.montecarlo.value_or(project::MonteCarloSection{});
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

// The named hardware profiles (core/model/hardware_profiles): picking one sets the sensor, every figure
// of the profile and, for a camera, the ceiling it was sized for (kept if the project has one).
void hardware_picker(panels::EditorState& s, project::Project next) {
  const auto& all = model::hardware_profiles();
  int current = -1;
  for (size_t i = 0; i < all.size(); ++i)
    if (all[i].profile.name == next.robot.name) current = static_cast<int>(i);
  const std::string preview = current >= 0 ? all[current].title : next.robot.name + " (custom)";
  if (ImGui::BeginCombo("hardware", preview.c_str())) {
    for (size_t i = 0; i < all.size(); ++i)
      if (ImGui::Selectable(all[i].title.c_str(), static_cast<int>(i) == current)) {
        next.robot = all[i].profile;
        next.sensor = all[i].sensor;
        if (!next.ceiling_height) next.ceiling_height = all[i].ceiling_height;
        apply(s, next, "hardware profile");
        s.doc.end_merge();
      }
    ImGui::EndCombo();
  }
  if (!next.robot.source.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("figures: %s", next.robot.source.c_str());
    ImGui::PopTextWrapPos();
  }
}

// A height that may be unset: a checkbox beside the number.
bool optional_field(const char* label, std::optional<double>& v, double fallback) {
  bool on = v.has_value();
  double shown = v.value_or(fallback);
  ImGui::PushID(label);
  bool changed = ImGui::Checkbox("##on", &on);
  ImGui::SameLine();
  if (!on) ImGui::BeginDisabled();
  changed |= ImGui::InputDouble(label, &shown, 0, 0, "%.2f");
  if (!on) ImGui::EndDisabled();
  ImGui::PopID();
  if (changed) v = on ? std::optional<double>(shown) : std::nullopt;
  return changed;
}

void hardware_fields(panels::EditorState& s, project::Project& next) {
  auto& r = next.robot;
  if (optional_field("ceiling height m", next.ceiling_height, 4.0)) apply(s, next, "ceiling height");
  if (field("sensor height m", r.sensor_height, "%.2f")) apply(s, next, "sensor height");
  if (optional_field("landmark height m", r.landmark_height, next.ceiling_height.value_or(3.5)))
    apply(s, next, "landmark height");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Markers without their own height; off: the ceiling height.");
  if (field("r_min m", r.r_min, "%.2f")) apply(s, next, "r_min");
  if (next.sensor == model::SensorType::camera_marker) {
    if (field("opening angle deg", r.opening_angle, "%.1f", deg)) apply(s, next, "opening angle");
    if (field("marker size m", r.marker_size, "%.3f")) apply(s, next, "marker size");
    if (field("sigma_p m", r.sigma_p, "%.4f")) apply(s, next, "sigma_p");
    if (ImGui::Checkbox("marker yaw measured", &r.marker_yaw)) apply(s, next, "marker yaw");
    if (r.marker_yaw && field("sigma_psi deg", r.sigma_psi, "%.2f", deg)) apply(s, next, "sigma_psi");
    const double radius = next.view().r_max;
    ImGui::TextDisabled(radius > 0.0 ? "visible radius at the default height: %.2f m" : "markers never wholly in view",
                        radius);
  }
  if (field("p_detect", r.p_detect, "%.3f") && r.p_detect > 0.0 && r.p_detect <= 1.0) apply(s, next, "p_detect");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The chance that a landmark in view is detected at a step (the real loop draws it).");
  int need = r.min_visible;
  if (ImGui::InputInt("min in view", &need) && need >= 0 && need <= 20) {
    r.min_visible = need;
    apply(s, next, "min in view");
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The fewest landmarks in view for a fix (3 for a NAV350 navigating); 0: no requirement.");
  if (ImGui::Checkbox("mounted on surfaces", &r.surface_mounted)) apply(s, next, "surface mounting");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Placement puts landmarks on the floor plan's mounting surfaces (walls, racks, columns).");
  if (ImGui::Checkbox("000's p-visibility (reproduce Table I)", &r.paper_visibility)) apply(s, next, "visibility rule");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Off (docs/model.md): a landmark inside the deviation ellipse never counts for a bearing or\n"
        "planar range row, where their linearization fails. On: 000's rule, which counts it.");
}

void draw_robot_profile(panels::EditorState& s) {
  project::Project next = s.doc.project();
  auto& r = next.robot;
  ImGui::PushItemWidth(-150 * s.ui_scale);
  hardware_picker(s, next);
  const char* sensors[] = {"range", "bearing", "range_bearing", "camera-marker"};
  int sensor = static_cast<int>(next.sensor);
  if (ImGui::Combo("Sensor", &sensor, sensors, 4)) {
    next.sensor = static_cast<model::SensorType>(sensor);
    apply(s, next, "Sensor");
  }
  if (field("p_min", next.p_min, "%.4f")) apply(s, next, "p_min");
  montecarlo_choices(s, next);
  if (field("d_max m (global)", next.d_max, "%.3f")) apply(s, next, "d_max");
  ImGui::Separator();
  if (field("sigma_v m/s", r.sigma_v, "%.4f")) apply(s, next, "sigma_v");
  if (field("sigma_omega rad/s", r.sigma_omega, "%.4f")) apply(s, next, "sigma_omega");
  if (next.sensor != model::SensorType::camera_marker) {
    if (field("sigma_r m", r.sigma_r, "%.4f")) apply(s, next, "sigma_r");
    if (field("sigma_b deg", r.sigma_b, "%.3f", deg)) apply(s, next, "sigma_b");
    if (field("fov m (r_max)", r.fov, "%.3f")) apply(s, next, "fov");
  }
  if (field("cruise speed m/s", r.cruise_speed, "%.3f")) apply(s, next, "cruise speed");
  if (field("turn rate rad/s", r.max_turn_rate, "%.3f")) apply(s, next, "turn rate");
  if (field("path tolerance m", r.path_tolerance, "%.3f")) apply(s, next, "path tolerance");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "How far the driven path may leave the drawn route in a corner. Sharper corners are\n"
        "driven slower on a tighter arc, or the robot stops and turns on the spot.");
  if (field("dt s", r.dt, "%.3f")) apply(s, next, "dt");
  ImGui::Separator();
  hardware_fields(s, next);
  if (!s.profile_error.empty()) ImGui::TextColored(ImVec4(0.85f, 0.1f, 0.1f, 1), "%s", s.profile_error.c_str());
  ImGui::PopItemWidth();
}

}  // namespace waymark::panels
