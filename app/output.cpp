#include "app/output.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/base/atomic_file.hpp"
#include "core/base/error.hpp"
#include "core/base/output_set.hpp"
#include "core/base/format.hpp"
#include "core/base/input_files.hpp"
#include "core/estimation/analysis.hpp"
#include "core/estimation/deviation.hpp"

namespace waymark::app {

namespace {
std::string& subject() {
  static std::string path;
  return path;
}
}  // namespace

void set_subject(const std::string& path) { subject() = path; }

std::string with_subject(const std::string& message) {
  if (subject().empty() || message.empty() || message[0] != '/') return message;
  // An absolute path that begins the message names its file already; a JSON pointer names no file.
  const auto colon = message.find(": ");
  std::error_code ec;
  if (colon != std::string::npos && std::filesystem::exists(message.substr(0, colon), ec)) return message;
  return subject() + ": " + message;
}

project::LoadResult load_project_reporting(const std::string& path) {
  auto r = project::load_project(path);
  set_subject(path);
  for (const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";
  for (const auto& w : estimation::route_occluder_warnings(r.project))
    std::cerr << "warning: " << path << ": " << w << "\n";
  return r;
}

void claim_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  std::vector<std::pair<std::string, std::string>> named;
  for (const auto& o : outputs)
    if (!o.second.empty() && o.second != "-") named.push_back(o);
  for (size_t i = 0; i < named.size(); ++i)
    for (size_t k = 0; k < i; ++k)
      if (base::same_file(named[i].second, named[k].second))
        throw Error(named[i].second + ": both " + named[k].first + " and " + named[i].first +
                    " name this one file; give each its own (nothing was written)");
  for (const auto& o : named) base::check_not_stdout(o.second);
}

void write_json_output(const std::string& path, const nlohmann::json& j) {
  if (path == "-") {
    std::cout << j.dump(2) << "\n";
    return;
  }
  base::check_output(path, false);  // a report never replaces the project, even where -o may
  base::write_file_atomic(path, j.dump(2) + "\n");
  std::cerr << "wrote " << path << "\n";
}

void print_analysis_summary(std::ostream& os, const project::Project& p, const estimation::ProjectAnalysis& a) {
  char buf[512];
  os << base::format("project %s: sensor %s, p_min %.4g (c = %.4f), d_max %.3g m, %zu landmarks\n", p.name.c_str(),
                     std::string(model::to_string(p.sensor)).c_str(), p.p_min, estimation::confidence_scale(p.p_min),
                     p.d_max, p.landmarks.size());
  auto route_line = [&](const estimation::TrajectoryAnalysis& ta) {
    const int T = ta.trajectory.T();
    const auto& xw = ta.trajectory.x[ta.worst_t];
    os << base::format(
        "  %-24s T %6d  length %7.2f m  off the drawing %.3f m  t_max %6d  worst a/d_max %.3f at t %d "
        "(%.2f, %.2f)  ",
        ("\"" + ta.trajectory.name + "\"").c_str(), T, ta.trajectory.length, ta.trajectory.max_deviation,
        ta.apriori.t_max, ta.worst_ratio, ta.worst_t, xw[0], xw[1]);
    if (ta.guarantee_holds()) {
      os << "guarantee holds\n";
    } else {
      const int f = ta.first_failure();
      const auto& xf = ta.trajectory.x[f];
      std::snprintf(buf, sizeof buf, "fails first at t %d (%.2f, %.2f): ", f, xf[0], xf[1]);
      os << buf << ta.failure_reason(f) << "\n";
    }
  };
  for (const auto& ta : a.trajectories)
    if (ta.lin.area < 0) route_line(ta);
  // An area: one line, then its failing lanes (the first few; analyze --json lists every lane).
  constexpr int failing_lanes_shown = 10;
  for (size_t i = 0; i < a.areas.size(); ++i) {
    const auto& e = a.areas[i];
    os << base::format(
        "  area %s: %d lanes, %d turns, %.0f m, entry covariance %.1f x Sigma_0 (%.3f m, %.2f deg), largest carry "
        "%.3f: guarantee holds on %s\n",
        quoted_name(e.name).c_str(), e.lanes, e.turns, e.length, e.scale, std::sqrt(e.Sigma_in(0, 0)),
        std::sqrt(e.Sigma_in(2, 2)) * 180.0 / M_PI, e.carry, e.holding_text().c_str());
    int shown = 0;
    for (const auto& ta : a.trajectories)
      if (ta.lin.area == static_cast<int>(i) && !ta.guarantee_holds() && shown++ < failing_lanes_shown) route_line(ta);
    if (shown > failing_lanes_shown) os << "  ... and " << shown - failing_lanes_shown << " more failing lanes\n";
  }
}

}  // namespace waymark::app
