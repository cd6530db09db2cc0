// The verdict panel: always on screen above the inspector, per route and overall (jobs::verdict_rows), in
// colour; a failing place is a button that brings the canvas to it.
#include <imgui.h>

#include "core/jobs/verdict.hpp"
#include "ui/panels/panels.hpp"
#include "ui/panels/probe.hpp"
#include "ui/panels/wrap_text.hpp"

namespace waymark::panels {
namespace {

ImVec4 colour(jobs::Tone t, bool stale) {
  if (stale) return {0.5f, 0.5f, 0.5f, 1};
  switch (t) {
    case jobs::Tone::good: return {0.1f, 0.55f, 0.2f, 1};
    case jobs::Tone::bad: return {0.85f, 0.15f, 0.1f, 1};
    case jobs::Tone::open: return {0.8f, 0.5f, 0.0f, 1};
    case jobs::Tone::unknown: break;
  }
  return {0.45f, 0.45f, 0.45f, 1};
}

void go_to(panels::EditorState& s, const Eigen::Vector2d& at, int trajectory) {
  s.canvas.view.centre = at;
  s.locate = at;
  if (trajectory >= 0 && trajectory < static_cast<int>(s.doc.project().trajectories.size()))
    s.doc.selection = {document::Selection::Kind::trajectory, trajectory, -1};
}

// Overall first, then the routes and areas: failing ones first.
std::vector<const jobs::VerdictRow*> in_order(const std::vector<jobs::VerdictRow>& rows) {
  auto overall = [](const jobs::VerdictRow& row) { return row.trajectory < 0 && row.area < 0; };
  auto failing = [](const jobs::VerdictRow& row) {
    return row.apriori_tone == jobs::Tone::bad || row.montecarlo_tone == jobs::Tone::bad;
  };
  std::vector<const jobs::VerdictRow*> order;
  for (const auto& row : rows)
    if (overall(row)) order.push_back(&row);
  for (const auto& row : rows)
    if (!overall(row) && failing(row)) order.push_back(&row);
  for (const auto& row : rows)
    if (!overall(row) && !failing(row)) order.push_back(&row);
  return order;
}

// The one-click fixes of a broken route: finish a route drawn half way (the Trajectory tool goes on adding to
// it), or delete it.
void broken_route_fixes(panels::EditorState& s, int ti) {
  const auto& routes = s.doc.project().trajectories;
  if (ti >= 0 && ti < static_cast<int>(routes.size()) && routes[ti].waypoints.size() < 2) {
    ImGui::SameLine();
    if (ImGui::SmallButton("finish")) {
      // As a tool change from the list: nothing half drawn by the last tool goes on into this one.
      s.canvas.polygon.clear();
      s.canvas.measure_a.reset();
      s.canvas.measure_b.reset();
      s.canvas.tool = canvas::Tool::trajectory;
      s.canvas.active_trajectory = ti;
      // A closed loop of one point is extended only once it is open again.
      if (routes[ti].closed) s.doc.edit("Finish route", [ti](project::Project& p) { p.trajectories[ti].closed = false; });
      s.doc.selection = document::Selection::of(document::Selection::Kind::trajectory, ti);
      panels::notify(s, "click on the canvas to add waypoints to \"" + routes[ti].name + "\"");
    }
    record_item("verdict");
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("delete")) {
    s.doc.edit("Delete broken route", [ti](project::Project& p) {
      if (ti >= 0 && ti < static_cast<int>(p.trajectories.size())) p.trajectories.erase(p.trajectories.begin() + ti);
    });
    s.doc.selection = {};
  }
  record_item("verdict");
}

// One row: its scope, the a-priori words, the real loop's, and why, with the buttons that go to the place.
void draw_row(panels::EditorState& s, const jobs::VerdictRow& row, bool stale) {
  ImGui::TextUnformatted(row.trajectory < 0 && row.area < 0 ? "Overall"
                         : row.area >= 0                    ? ("Area \"" + row.scope + "\"").c_str()
                                                            : ("Route \"" + row.scope + "\"").c_str());
  ImGui::Indent(10 * s.ui_scale);
  wrapped_text(colour(row.apriori_tone, stale), "a priori: " + (row.apriori.empty() ? "not computed yet" : row.apriori));
  if (row.fails_at) {
    if (ImGui::SmallButton("show")) go_to(s, *row.fails_at, row.trajectory);
    record_item("verdict");
  }
  if (row.broken) broken_route_fixes(s, row.trajectory);
  if (!row.crossing.empty()) {
    wrapped_text(colour(jobs::Tone::bad, stale), "route: " + row.crossing);
    if (row.crossing_at) {
      if (ImGui::SmallButton("show crossing")) go_to(s, *row.crossing_at, row.trajectory);
      record_item("verdict crossing");
    }
  }
  wrapped_text(colour(row.montecarlo_tone, stale), "Monte Carlo: " + (row.montecarlo.empty() ? "not run yet" : row.montecarlo));
  if (!row.why.empty()) {
    const float last = wrapped_text(colour(jobs::Tone::open, stale), "why: " + row.why);
    if (row.look_at) {
      // Beside the last line where the button fits, else below it (issue 47: it was cut off at the right).
      const ImGuiStyle& style = ImGui::GetStyle();
      const float button = ImGui::CalcTextSize("look").x + 2 * style.FramePadding.x;
      if (last + style.ItemSpacing.x + button <= ImGui::GetContentRegionAvail().x) ImGui::SameLine();
      if (ImGui::SmallButton("look")) go_to(s, *row.look_at, row.trajectory);
    }
  }
  ImGui::Unindent(10 * s.ui_scale);
}

// Markers dropped outside the workspace: no route reaches them there, and a crew cannot set them out.
void markers_outside(panels::EditorState& s) {
  const auto& p = s.doc.project();
  std::string outside;
  int first = -1, count = 0;
  for (size_t i = 0; i < p.landmarks.size(); ++i) {
    const auto& l = p.landmarks[i];
    if (l.x >= p.bounds[0] && l.x <= p.bounds[2] && l.y >= p.bounds[1] && l.y <= p.bounds[3]) continue;
    if (++count <= 5) outside += (outside.empty() ? "" : ", ") + (l.number > 0 ? std::to_string(l.number) : l.id);
    if (first < 0) first = static_cast<int>(i);
  }
  if (count == 0) return;
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextColored(colour(jobs::Tone::open, false), "%d marker%s outside the workspace: %s%s", count,
                     count == 1 ? "" : "s", outside.c_str(), count > 5 ? ", ..." : "");
  ImGui::PopTextWrapPos();
  if (ImGui::SmallButton("show marker")) {
    s.canvas.view.centre = p.landmarks[first].position();
    s.doc.selection = document::Selection::of(document::Selection::Kind::landmark, first);
  }
}

}  // namespace

void draw_verdict(panels::EditorState& s) {
  const auto& r = s.live.results();
  if (s.doc.project().trajectories.empty() && s.doc.project().areas.empty()) {
    ImGui::TextDisabled(s.doc.project().formation ? "A formation: its trace(P_inf) is under Selection; no routes."
                                                  : "No routes yet: draw one with the Trajectory tool.");
    return;
  }
  const bool stale = r && r->revision != s.doc.revision();
  const auto rows =
      jobs::verdict_rows(s.doc.project(), r ? r->analysis.get() : nullptr, r ? r->montecarlo.get() : nullptr);
  if (stale) ImGui::TextDisabled("(results of an older revision; computing)");
  if (r && !r->analysis_error.empty())
    ImGui::TextColored(colour(jobs::Tone::bad, false), "analysis: %s", r->analysis_error.c_str());
  const auto order = in_order(rows);
  // A long list scrolls.
  ImGui::BeginChild("verdict", ImVec2(0, std::min(260.0f, 30.0f + 80.0f * order.size()) * s.ui_scale), false);
  int id = 0;
  for (const auto* row : order) {
    ImGui::PushID(id++);
    draw_row(s, *row, stale);
    ImGui::PopID();
  }
  markers_outside(s);
  ImGui::EndChild();
}

}  // namespace waymark::panels
