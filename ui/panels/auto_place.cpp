#include <imgui.h>

#include <cmath>
#include <string>

#include "core/session/editor_jobs.hpp"
#include "ui/document/edits.hpp"
#include "ui/panels/dialog.hpp"
#include "ui/panels/panels.hpp"
#include "ui/panels/probe.hpp"

namespace waymark::panels {

namespace {

// A job J on the document as it stands, whose result becomes the undo step `edit`.
template <class J, class Options>
void start_document_job(panels::EditorState& s, std::string edit, Options o) {
  s.placement_edit = std::move(edit);
  auto snap = std::make_shared<session::Snapshot>();
  snap->project = s.doc.project();
  if (!s.live.worker().start(std::make_shared<J>(std::move(snap), std::move(o)), s.doc.revision()))
    panels::notify(s, "a job is running", true);
}

// The repair of `place --validate` on the document: every landmark kept (an extension), validated in the real
// loop with the live check's episode rule, and repaired round by round.
void start_repair(panels::EditorState& s) {
  const auto& p = s.doc.project();
  jobs::RepairOptions o;
  o.placement = s.placement;
  o.placement.extend = true;
  o.validation = session::live_episodes(p, s.settings.montecarlo_episodes);
  o.validation.threads = s.montecarlo_threads;
  start_document_job<session::RepairJob>(s, "Repair", std::move(o));
}

void start_placement(panels::EditorState& s, placement::Options o) {
  std::string edit = o.extend ? "Extend" : "Auto-place";
  start_document_job<session::PlacementJob>(s, std::move(edit), std::move(o));
}

// The running job: its stage and time left in the bar, the detail wrapped below it (issue 47: "ng 401 placed"
// was cut), and Cancel.
void draw_running(panels::EditorState& s) {
  auto& w = s.live.worker();
  const auto st = w.status();
  const float f = st.progress.fraction >= 0 ? static_cast<float>(st.progress.fraction) : 0.0f;
  std::string label = st.progress.stage.empty() ? "starting" : st.progress.stage;
  auto left = s.job_clock.left(st.progress.stage, st.progress.fraction, ImGui::GetTime());
  if (st.progress.timed)  // the whole placement's time left, pilot and second plan included
    left = st.progress.left_s >= 0.0 ? std::optional<double>(st.progress.left_s) : std::nullopt;
  if (left)
    label += *left < 90.0 ? " (about " + std::to_string(static_cast<int>(std::ceil(*left))) + " s left)"
                          : " (about " + std::to_string(static_cast<int>(std::ceil(*left / 60.0))) + " min left)";
  ImGui::ProgressBar(f, ImVec2(-1, 0), label.c_str());
  if (!st.progress.detail.empty()) ImGui::TextWrapped("%s", st.progress.detail.c_str());
  if (ImGui::Button("Cancel", ImVec2(-1, 0))) w.cancel_job();
}

// A plan of 1,735 markers is not replaced without asking: replace them, keep them and add (Extend), or cancel.
void ask_replace(panels::EditorState& s, int movable) {
  if (s.confirm_replace) ImGui::OpenPopup("Replace the landmarks?");
  if (!ImGui::BeginPopupModal("Replace the landmarks?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("The plan has %d landmarks that are not fixed.", movable);
  ImGui::TextUnformatted(
      "Auto-place replaces them with a new plan; Keep and add only adds where the\n"
      "guarantee fails (a repair). Fixed landmarks are kept either way.");
  const Answer answer = two_ways_or_cancel("Replace them", "replace landmarks", "Keep them and add", "keep landmarks");
  const bool replace = answer == Answer::first, keep = answer == Answer::second;
  const bool cancel = answer == Answer::cancel || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
  if (replace || keep || cancel) {
    s.confirm_replace = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  if (replace) start_placement(s, s.placement);
  if (keep) {
    placement::Options o = s.placement;
    o.extend = true;
    start_placement(s, std::move(o));
  }
}

// Auto-place (asking before it replaces), and Repair here after an edit that breaks the guarantee (a new aisle, a
// moved rack): keep every marker, add where it fails.
void draw_placement(panels::EditorState& s) {
  const auto& p = s.doc.project();
  ImGui::Checkbox("Prune and polish", &s.placement.prune);
  ImGui::Checkbox("Redundant (any one may fail)", &s.placement.redundancy);
  int movable = 0;
  for (const auto& l : p.landmarks) movable += !l.fixed;
  const bool auto_place = ImGui::Button("Auto-place landmarks", ImVec2(-1, 0));
  record_item("auto-place");
  if (auto_place) {
    if (movable == 0)
      start_placement(s, s.placement);
    else
      s.confirm_replace = true;
  }
  ImGui::TextDisabled("Fixed landmarks are kept; the others are replaced.");
  ask_replace(s, movable);
  const auto& r = s.live.results();
  const bool fails = r && r->revision == s.doc.revision() && r->analysis && !r->analysis->guarantee_holds();
  if (!fails || p.landmarks.empty()) return;
  const bool repair = ImGui::Button("Repair here", ImVec2(-1, 0));
  record_item("repair here");
  if (repair) start_repair(s);
  ImGui::TextDisabled("Keeps every landmark, adds where the guarantee fails, and repairs until the real loop meets "
                      "p_min (as place --validate).");
}

}  // namespace

void draw_auto_place(panels::EditorState& s) {
  if (s.live.worker().job_running()) return draw_running(s);
  const auto& p = s.doc.project();
  if (!p.trajectories.empty() || !p.areas.empty()) draw_placement(s);
  if (p.formation && ImGui::Button("Optimize formation", ImVec2(-1, 0))) {
    try {
      formation::validate_section(*p.formation, p.name.empty() ? "project" : p.name);
      s.live.worker().start(std::make_shared<session::FormationOptimizeJob>(p.formation->team, p.formation->optimizer),
                            s.doc.revision());
    } catch (const std::exception& e) {
      panels::notify(s, e.what(), true);
    }
  }
}

}  // namespace waymark::panels
