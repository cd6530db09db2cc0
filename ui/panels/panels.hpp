#pragma once
// The editor's panels, each a free function drawing into the current ImGui window.
#include "ui/panels/state.hpp"

namespace waymark::panels {

void draw_tools(panels::EditorState& s);          // tool buttons, snapping, layers
void draw_inspector(panels::EditorState& s);      // the selected item
void draw_verdict(panels::EditorState& s);        // pass or fail, per route and overall, always visible
void draw_robot_profile(panels::EditorState& s);  // the robot profile and the guarantee, with validation
void draw_auto_place(panels::EditorState& s);     // auto-place with progress and cancel; formation optimizer
void draw_plots(panels::EditorState& s);          // a_t vs d_max, p_MC over episodes, trace(P_k) vs trace(P_inf)
// The room left of a plot for its y ticks y0 and y1 (as printed, %.3g), px: the frame starts after the widest.
float y_axis_margin(double y0, double y1);
void draw_status_bar(panels::EditorState& s);     // what the worker is doing
void draw_file_browser(panels::EditorState& s);   // the in-app open / save-as dialog
void open_file_browser(panels::EditorState& s, bool saving);
// The browser as a path picker for another dialog: `done` gets the path, `cancelled` runs on Cancel; it
// lists the files with one of `extensions` (lower case, with the dot), every file when empty.
void pick_file(panels::EditorState& s, std::string title, bool saving, const std::filesystem::path& start,
               std::function<void(const std::filesystem::path&)> done, std::function<void()> cancelled,
               std::vector<std::string> extensions = {});
void draw_floorplan_import(panels::EditorState& s);  // File > Import floor plan (background, cancellable)
void draw_layout_import(panels::EditorState& s);     // File > Import layout (VDMA LIF, background)
void start_layout_import(panels::EditorState& s);
void draw_export_plan(panels::EditorState& s);  // File > Export plan (every installation format)
// What the dialogs' Import and Export buttons do: start the job from the dialog's fields (the dialog's
// draw function picks the outcome up on a later frame).
void start_floorplan_import(panels::EditorState& s);
void start_export(panels::EditorState& s);

}  // namespace waymark::panels
