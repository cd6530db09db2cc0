#include <imgui.h>

#include <cstdio>

#include "ui/panels/panels.hpp"
#include "ui/panels/probe.hpp"

namespace waymark::panels {
namespace {

ImVec4 verdict_colour(montecarlo::Verdict v) {
  switch (v) {
    case montecarlo::Verdict::meets: return {0.1f, 0.55f, 0.2f, 1};
    case montecarlo::Verdict::fails: return {0.85f, 0.2f, 0.1f, 1};
    case montecarlo::Verdict::undecided: return {0.8f, 0.5f, 0.0f, 1};
  }
  return {0, 0, 0, 1};
}

}  // namespace

void draw_status_bar(panels::EditorState& s) {
  const auto st = s.live.worker().status();
  const auto& r = s.live.results();
  const bool stale = r && r->revision != s.doc.revision();
  // The cursor's readout keeps the right end; everything else is clipped short of it, so that a long
  // message never covers the coordinates (issue 33 point 7).
  char readout[96] = "";
  if (s.canvas.cursor)
    std::snprintf(readout, sizeof readout, "%.3f, %.3f m   %s", s.canvas.cursor->x(), s.canvas.cursor->y(),
                  canvas::tool_name(s.canvas.tool));
  // As wide as the longest readout the hall can give, so that the clip does not jump with the digits.
  const float readout_w = ImGui::CalcTextSize("-00000.000, -00000.000 m   Forbidden zone").x;
  const ImVec2 win = ImGui::GetWindowPos();
  const float clip_right = win.x + ImGui::GetWindowWidth() - readout_w - 24 * s.ui_scale;
  ImGui::PushClipRect(win, ImVec2(clip_right, win.y + ImGui::GetWindowHeight()), true);
  // What the worker is doing, then what is shown, then the last message.
  if (!st.job.empty()) {
    ImGui::Text("%s: %s %s", st.job.c_str(), st.progress.stage.c_str(), st.progress.detail.c_str());
  } else if (st.busy) {
    ImGui::Text("worker: revision %llu, %s %s", static_cast<unsigned long long>(st.revision),
                std::string(session::to_string(st.stage)).c_str(),
                st.stage == session::Stage::montecarlo ? st.progress.detail.c_str() : "");
  } else {
    ImGui::TextDisabled("worker idle");
  }
  // The background tasks (imports, exports, decoding), each by its name and its last report.
  for (const auto& [name, progress] : s.tasks.running()) {
    ImGui::SameLine(0, 24 * s.ui_scale);
    if (progress.fraction >= 0.0 && !progress.stage.empty())
      ImGui::Text("%s: %s %.0f%%", name.c_str(), progress.stage.c_str(), 100.0 * progress.fraction);
    else
      ImGui::Text("%s...", name.c_str());
  }
  ImGui::SameLine(0, 24 * s.ui_scale);
  // The a-priori check and the Monte Carlo verdict are two different statements: each says which it is.
  if (r && r->analysis) {
    ImGui::Text("a priori: guarantee %s%s", project::apriori_word(r->analysis->guarantee_holds()),
                stale ? " (older revision)" : "");
  }
  if (r && r->montecarlo) {
    const auto& m = *r->montecarlo;
    ImGui::SameLine(0, 24 * s.ui_scale);
    const montecarlo::Verdict v = m.decisive();
    const char* what = project::verdict_word(v);
    ImGui::TextColored(
        stale ? ImVec4(0.5f, 0.5f, 0.5f, 1) : verdict_colour(v),
        "Monte Carlo%s: %s p_min %.4g: p_MC %.4f [%.4f, %.4f], p_run %.3f [%.3f, %.3f], %lld episodes%s%s",
        m.guarantee == montecarlo::Guarantee::run ? " (whole runs)" : "", what, m.p_min, m.p_mc, m.interval.lo,
        m.interval.hi, m.p_run, m.p_run_interval.lo, m.p_run_interval.hi, static_cast<long long>(m.episodes_done),
        m.complete() ? "" : " so far", stale ? " (older revision)" : "");
  }
  if (r && !r->analysis_error.empty()) {
    ImGui::SameLine(0, 24 * s.ui_scale);
    ImGui::TextColored(ImVec4(0.85f, 0.2f, 0.1f, 1), "%s", r->analysis_error.c_str());
  }
  if (!s.status.text.empty()) {
    ImGui::SameLine(0, 24 * s.ui_scale);
    ImGui::TextColored(s.status.error ? ImVec4(0.85f, 0.2f, 0.1f, 1) : ImVec4(0.3f, 0.3f, 0.3f, 1), "%s",
                       s.status.text.c_str());
  }
  const bool clipped = ImGui::GetItemRectMax().x > clip_right;
  ImGui::PopClipRect();
  if (clipped && !s.status.text.empty() &&
      ImGui::IsMouseHoveringRect(win, ImVec2(clip_right, win.y + ImGui::GetWindowHeight())))
    ImGui::SetTooltip("%s", s.status.text.c_str());  // the whole of a message the bar cut short
  if (readout[0]) {
    const float w = ImGui::CalcTextSize(readout).x;
    ImGui::SameLine(ImGui::GetWindowWidth() - w - 12 * s.ui_scale);
    ImGui::TextUnformatted(readout);
    record_item("cursor readout");
  }
}

}  // namespace waymark::panels
