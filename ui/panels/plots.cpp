#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/panels/panels.hpp"
#include "ui/panels/probe.hpp"

namespace waymark::panels {
namespace {

// A plot area in the current window: data ranges mapped onto a rectangle, axes drawn with their ends.
struct Frame {
  ImVec2 p0, p1;
  double x0, x1, y0, y1;
  ImDrawList* dl;
  // Above `knee` (> 0) the y axis is logarithmic, so that an a_t hundreds of times d_max shows its size
  // and d_max keeps the lower half of the plot.
  double knee = 0.0;
  double fy_of(double y) const {
    if (knee > 0.0 && y1 > knee) {
      if (y <= knee) return 0.5 * (y - y0) / std::max(knee - y0, 1e-12);
      return 0.5 + 0.5 * std::log(y / knee) / std::log(y1 / knee);
    }
    return (y - y0) / std::max(y1 - y0, 1e-12);
  }
  ImVec2 at(double x, double y) const {
    const double fx = (x - x0) / std::max(x1 - x0, 1e-12), fy = fy_of(y);
    return {static_cast<float>(p0.x + fx * (p1.x - p0.x)), static_cast<float>(p1.y - fy * (p1.y - p0.y))};
  }
  double x_of(float px) const { return x0 + (px - p0.x) / std::max(p1.x - p0.x, 1.0f) * (x1 - x0); }
};

}  // namespace

float y_axis_margin(double y0, double y1) {
  char top[32], low[32];
  std::snprintf(top, sizeof top, "%.3g", y1);
  std::snprintf(low, sizeof low, "%.3g", y0);
  // As wide as the widest tick ("0.00756" is wider than "0.000"): a tick never runs into the frame, where
  // the axis's unit stands (issue 47 point 4).
  return std::max({ImGui::CalcTextSize("0.000 ").x, ImGui::CalcTextSize(top).x + 6, ImGui::CalcTextSize(low).x + 6}) +
         4;
}

namespace {

Frame begin_frame(const char* id, double x0, double x1, double y0, double y1, const char* xlabel, const char* ylabel) {
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(id, ImVec2(std::max(avail.x, 50.0f), std::max(avail.y, 40.0f)));
  char top[32], low[32];
  std::snprintf(top, sizeof top, "%.3g", y1);
  std::snprintf(low, sizeof low, "%.3g", y0);
  const float left = y_axis_margin(y0, y1), bottom = ImGui::GetTextLineHeight() + 6;
  Frame f{ImVec2(origin.x + left, origin.y + 4),
          ImVec2(origin.x + avail.x - 8, origin.y + avail.y - bottom),
          x0,
          x1,
          y0,
          y1,
          ImGui::GetWindowDrawList()};
  f.dl->AddRectFilled(f.p0, f.p1, IM_COL32(255, 255, 255, 255));
  f.dl->AddRect(f.p0, f.p1, IM_COL32(120, 120, 120, 255));
  char buf[64];
  const ImU32 grey = IM_COL32(90, 90, 90, 255);
  f.dl->AddText(ImVec2(origin.x, f.p0.y), grey, top);
  f.dl->AddText(ImVec2(origin.x, f.p1.y - ImGui::GetTextLineHeight()), grey, low);
  std::snprintf(buf, sizeof buf, "%.4g", x0);
  f.dl->AddText(ImVec2(f.p0.x, f.p1.y + 2), grey, buf);
  std::snprintf(buf, sizeof buf, "%.4g", x1);
  f.dl->AddText(ImVec2(f.p1.x - ImGui::CalcTextSize(buf).x, f.p1.y + 2), grey, buf);
  f.dl->AddText(ImVec2(0.5f * (f.p0.x + f.p1.x) - ImGui::CalcTextSize(xlabel).x / 2, f.p1.y + 2), grey, xlabel);
  f.dl->AddText(ImVec2(f.p0.x + 6, f.p0.y + 2), grey, ylabel);
  return f;
}

void line(const Frame& f, const std::vector<double>& xs, const std::vector<double>& ys, ImU32 col, float w = 1.5f) {
  std::vector<ImVec2> pts;
  pts.reserve(xs.size());
  for (size_t i = 0; i < xs.size(); ++i) pts.push_back(f.at(xs[i], std::clamp(ys[i], f.y0, f.y1)));
  if (pts.size() >= 2) f.dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), col, 0, w);
}

// a_t against d_max(x*_t) along the chosen trajectory; the stretch after t_max shaded; hovering shows
// where on the path that step is (the canvas draws the marker).
void guarantee_plot(panels::EditorState& s) {
  const auto& r = s.live.results();
  if (!r || !r->analysis || r->analysis->trajectories.empty()) {
    ImGui::TextDisabled("No analysis yet: draw a trajectory with at least two waypoints.");
    return;
  }
  const auto& list = r->analysis->trajectories;
  s.plot_trajectory = std::clamp(s.plot_trajectory, 0, static_cast<int>(list.size()) - 1);
  const auto sel = s.doc.selection;
  if ((sel.kind == document::Selection::Kind::trajectory || sel.kind == document::Selection::Kind::waypoint) &&
      sel.index < static_cast<int>(list.size()))
    s.plot_trajectory = sel.index;
  const auto& a = list[s.plot_trajectory];
  if (!a.broken.empty()) {
    ImGui::TextColored(ImVec4(0.85f, 0.15f, 0.1f, 1), "This route cannot be analysed: %s", a.broken.c_str());
    return;
  }
  const int T = a.trajectory.T();
  const double dt = r->snapshot->project.robot.dt;
  std::vector<double> ts(T + 1), at(a.apriori.a.begin(), a.apriori.a.end()),
      dmax(a.lin.d_max.begin(), a.lin.d_max.end());
  for (int t = 0; t <= T; ++t) ts[t] = t * dt;
  double ymax = 0, worst = 0;
  int worst_t = 0;
  for (int t = 0; t <= T; ++t) {
    const double v = std::isfinite(at[t]) ? at[t] : 0.0;
    ymax = std::max({ymax, v, dmax[t]});
    if (dmax[t] > 0 && v / dmax[t] > worst) worst = v / dmax[t], worst_t = t;
  }
  const double d_top = *std::max_element(dmax.begin(), dmax.end());
  // Past 3 d_max the axis turns logarithmic: the size of a failure shows instead of being cut at the top.
  const bool log_scale = ymax > 3.0 * d_top && d_top > 0;
  ymax = log_scale ? ymax * 1.2 : ymax * 1.1;
  ImGui::Text("%s: t_max = %d of T = %d", a.trajectory.name.c_str(), a.apriori.t_max, T);
  if (worst > 1.0) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.85f, 0.15f, 0.1f, 1), "worst a_t %.3g m = %.3gx d_max at t = %d (%.1f s)", at[worst_t],
                       worst, worst_t, worst_t * dt);
  }
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(0.1f, 0.3f, 0.85f, 1), "a_t");
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(0.1f, 0.55f, 0.2f, 1), "d_max");
  Frame f = begin_frame("##guarantee", 0, std::max(T * dt, dt), 0, std::max(ymax, 1e-3), "time along the path, s",
                        log_scale ? "m (log above d_max)" : "m");
  if (log_scale) {
    f.knee = d_top;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", d_top);
    const ImVec2 k = f.at(f.x0, d_top);
    f.dl->AddLine(ImVec2(f.p0.x, k.y), ImVec2(f.p1.x, k.y), IM_COL32(160, 160, 160, 120), 1.0f);
    f.dl->AddText(ImVec2(k.x - ImGui::CalcTextSize(buf).x - 4, k.y - ImGui::GetTextLineHeight() / 2),
                  IM_COL32(90, 90, 90, 255), buf);
  }
  // The failing stretch: every step with a_t > d_max(x*_t).
  for (int t = 0; t <= T; ++t)
    if (at[t] > dmax[t]) {
      const ImVec2 q0 = f.at(std::max(0.0, (t - 0.5) * dt), f.y1), q1 = f.at(std::min(T * dt, (t + 0.5) * dt), f.y0);
      f.dl->AddRectFilled(q0, q1, IM_COL32(230, 60, 40, 60));
    }
  line(f, ts, dmax, IM_COL32(30, 140, 50, 255), 2.0f);
  line(f, ts, at, IM_COL32(30, 80, 220, 255), 1.5f);
  if (ImGui::IsItemHovered()) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    const int t = std::clamp(static_cast<int>(std::lround(f.x_of(m.x) / dt)), 0, T);
    f.dl->AddLine(f.at(t * dt, f.y0), f.at(t * dt, f.y1), IM_COL32(200, 0, 200, 200), 1.0f);
    s.locate = a.trajectory.x[t].head<2>();
    ImGui::SetTooltip("t = %d (%.1f s)\na_t = %.3f m\nd_max = %.3f m", t, t * dt, at[t], dmax[t]);
  }
}

// Why the run stopped, and a button that runs it on (the batches already run are kept).
void more_episodes(panels::EditorState& s, const montecarlo::Result& m) {
  if (!s.live.results() || s.live.results()->revision != s.doc.revision()) return;
  if (!m.complete()) {
    if (s.live.runs_more(s.doc.revision()))
      ImGui::TextDisabled("Running: %lld of the %lld episodes asked for.", static_cast<long long>(m.episodes_done),
                          static_cast<long long>(m.episodes_total));
    else
      ImGui::TextDisabled("Running: %lld episodes so far; it goes on until every route is decided.",
                          static_cast<long long>(m.episodes_done));
    return;
  }
  ImGui::TextDisabled("%s", m.stopped_early
                                ? "Stopped: every route is decided at the 99% level."
                                : ("Ran the " + std::to_string(m.episodes_done) + " episodes asked for.").c_str());
  const std::int64_t b = montecarlo::auto_batch;
  const std::int64_t next = std::min<std::int64_t>(
      montecarlo::max_episodes, (std::max<std::int64_t>(2 * m.episodes_done, m.episodes_done + 1000) + b - 1) / b * b);
  if (next <= m.episodes_done) return;
  ImGui::SameLine();
  const bool pressed = ImGui::SmallButton(("Run " + std::to_string(next - m.episodes_done) + " more episodes").c_str());
  record_item("run more");
  if (pressed) s.live.run_more(next, s.doc.revision());
}

void montecarlo_plot(panels::EditorState& s) {
  ImGui::Dummy(ImVec2(0, 0));
  record_item("p_MC tab content");
  const auto& h = s.live.mc_history();
  const auto& p = s.doc.project();
  if (h.empty() && p.formation && p.trajectories.empty()) {
    // A formation has no route for the Monte Carlo of p_MC to drive: 003 checks it with the EKF.
    ImGui::TextWrapped(
        "A formation is checked with the EKF (003): trace(P_k) of the team's filter against the steady state "
        "trace(P_inf), not with the Monte Carlo of p_MC, which drives routes.");
    if (ImGui::Button("Show the EKF check")) s.plots_show_ekf = true;
    return;
  }
  if (h.empty()) {
    ImGui::TextDisabled("Monte Carlo has not reported yet.");
    return;
  }
  const double p_min = s.live.results() ? s.live.results()->snapshot->project.p_min : 0.99;
  double lo = p_min, hi = 1.0;
  for (const auto& q : h) lo = std::min(lo, q.lo);
  lo = std::max(0.0, lo - 0.01);
  ImGui::Text("p_MC = %.4f  [%.4f, %.4f]  after %.0f episodes (p_min %.3f; band: 95%% over episodes)", h.back().p,
              h.back().lo, h.back().hi, h.back().episodes, p_min);
  if (s.live.results() && s.live.results()->montecarlo) {
    const auto& m = *s.live.results()->montecarlo;
    ImGui::Text("p_run = %.4f  [%.4f, %.4f]: %lld of %lld runs never left d_max. Verdict (%s): %s%s", m.p_run,
                m.p_run_interval.lo, m.p_run_interval.hi, static_cast<long long>(m.clean),
                static_cast<long long>(m.episodes_done * static_cast<std::int64_t>(m.trajectories.size())),
                m.guarantee == montecarlo::Guarantee::run ? "whole runs" : "steps",
                std::string(montecarlo::to_string(m.decisive())).c_str(), m.complete() ? "" : " so far");
    more_episodes(s, m);
  }
  const Frame f = begin_frame("##pmc", 0, std::max(h.back().episodes, 1.0), lo, hi, "episodes", "p_MC");
  // The interval as a band: one quad per batch step (the band need not be convex).
  for (size_t i = 1; i < h.size(); ++i)
    f.dl->AddQuadFilled(f.at(h[i - 1].episodes, h[i - 1].hi), f.at(h[i].episodes, h[i].hi),
                        f.at(h[i].episodes, h[i].lo), f.at(h[i - 1].episodes, h[i - 1].lo), IM_COL32(30, 80, 220, 40));
  std::vector<double> xs, ps, los, his;
  for (const auto& q : h) xs.push_back(q.episodes), ps.push_back(q.p), los.push_back(q.lo), his.push_back(q.hi);
  line(f, xs, los, IM_COL32(30, 80, 220, 120), 1.0f);
  line(f, xs, his, IM_COL32(30, 80, 220, 120), 1.0f);
  line(f, xs, ps, IM_COL32(30, 80, 220, 255), 2.0f);
  if (h.size() == 1) {  // one batch: its interval as a bar, so the band shows from the first report
    const ImVec2 a = f.at(h[0].episodes, h[0].lo), b = f.at(h[0].episodes, h[0].hi);
    f.dl->AddRectFilled(ImVec2(a.x - 4, b.y), ImVec2(a.x + 4, a.y), IM_COL32(30, 80, 220, 60));
    f.dl->AddCircleFilled(f.at(h[0].episodes, h[0].p), 3.5f, IM_COL32(30, 80, 220, 255));
  }
  f.dl->AddLine(f.at(f.x0, p_min), f.at(f.x1, p_min), IM_COL32(200, 40, 40, 200), 1.0f);
}

void trace_plot(panels::EditorState& s) {
  const auto& r = s.live.results();
  if (!r || !r->ekf || r->ekf->trace_P.empty()) {
    ImGui::TextDisabled("No formation EKF check yet.");
    return;
  }
  const auto& e = *r->ekf;
  ImGui::Text("trace(P_k) settles at %.5f; trace(P_inf) = %.5f (%+.1f%%)", e.settled_trace, e.trace_P_inf,
              100.0 * e.relative_difference);
  double ymax = e.trace_P_inf;
  for (double v : e.trace_P) ymax = std::max(ymax, v);
  const Frame f = begin_frame("##trace", 0, static_cast<double>(e.trace_P.size()), 0, ymax * 1.05, "step k", "m^2");
  std::vector<double> xs(e.trace_P.size());
  for (size_t i = 0; i < xs.size(); ++i) xs[i] = static_cast<double>(i);
  line(f, xs, e.trace_P, IM_COL32(30, 80, 220, 255), 1.5f);
  f.dl->AddLine(f.at(f.x0, e.trace_P_inf), f.at(f.x1, e.trace_P_inf), IM_COL32(200, 40, 40, 255), 2.0f);
}

}  // namespace

void draw_plots(panels::EditorState& s) {
  if (!ImGui::BeginTabBar("plots")) return;
  if (ImGui::BeginTabItem("a_t vs d_max")) {
    guarantee_plot(s);
    ImGui::EndTabItem();
  }
  const bool montecarlo_open = ImGui::BeginTabItem("p_MC");
  record_item("tab p_MC");
  if (montecarlo_open) {
    montecarlo_plot(s);
    ImGui::EndTabItem();
  }
  const bool show_ekf = s.plots_show_ekf;
  s.plots_show_ekf = false;
  if (ImGui::BeginTabItem("trace(P_k)", nullptr, show_ekf ? ImGuiTabItemFlags_SetSelected : 0)) {
    trace_plot(s);
    ImGui::EndTabItem();
  }
  ImGui::EndTabBar();
}

}  // namespace waymark::panels
