#pragma once
// The printable installation plan as scene primitives: the drawing (core/scene at a chosen scale, each
// marker a group of its own), and the page around it: frame, legend, north arrow, axis titles, the marker
// table and a title block with the guarantee, date, revision, author and sheet number. A plan that fails
// its guarantee or its Monte Carlo check carries a FAILS banner. Where the hall does not fit at the scale
// asked for, page 1 is an overview with the tiles marked and every tile follows on a sheet of its own,
// never clipped. Cairo draws the sheets to PDF; svg_sink.hpp writes page 1 as SVG with text kept as text.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/estimation/analysis.hpp"
#include "core/installation/installation_list.hpp"
#include "core/project/project.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/view.hpp"

namespace waymark::sheet {

enum class Paper { a4, a3 };
Paper parse_paper(const std::string& s);  // "A4" | "A3", case-insensitive

struct SheetOptions {
  Paper paper = Paper::a4;  // landscape
  int scale = 0;            // 1:scale; 0 picks the largest standard scale at which the hall fits
  bool fov = false;         // the field-of-view circles
  installation::InstallationOptions installation;
  // A raster floor plan's pixels, placed (imports::floorplan_picture); empty: the plan's frame only.
  std::optional<scene::Picture> floorplan_picture;
  // The title block's fields; empty: the project's "sheet" section (project::SheetInfo).
  std::string revision, author, date;
  // The Monte Carlo run the plan reports (the editor's live one, say); empty: the one recorded in the project.
  std::optional<project::MonteCarloSummary> montecarlo;
};

// Items that belong together (a marker with its label, a reference point), kept as one group by sinks
// that can (SVG <g id="...">).
struct SheetGroup {
  std::string id;  // "marker-12", "reference-A"
  std::vector<scene::Item> items;
};

// A drawing on a page: the scene seen through `view`, clipped to `box`.
struct SheetDrawing {
  Eigen::Vector4d box = Eigen::Vector4d::Zero();  // x, y, w, h on the page, pt
  scene::View view;                               // world -> the box (pt, from its top-left)
  scene::Scene scene;
  std::vector<SheetGroup> groups;  // world items drawn over the scene
};

struct SheetPage {
  std::optional<SheetDrawing> drawing;
  std::vector<scene::Item> items;  // page coordinates, pt from the top-left, drawn over the drawing
};

struct Sheet {
  double width = 0.0, height = 0.0;  // pt
  int scale = 0;                     // the 1:scale of the drawing (of the tiles where tiled)
  int overview_scale = 0;            // tiled: the overview's scale; else 0
  int tiles = 0;                     // sheets after the overview that hold the drawing's tiles
  bool fails = false;                // the FAILS banner is on
  std::vector<SheetPage> pages;      // overview or drawing, tiles, then the marker table's continuation
  std::vector<std::string> notes;    // e.g. "tiled over 6 sheets at 1:50"
};

// `analysis` may be null (the title block then says the guarantee was not checked).
Sheet build_sheet(const project::Project& p, const estimation::ProjectAnalysis* analysis, const SheetOptions& o);

}  // namespace waymark::sheet
