#pragma once
// What each fuzz target does with one input, shared by the libFuzzer targets (clang, build-fuzz) and the
// regression test that replays tests/fuzz/regressions/ in every CI run (tests/robustness). Each returns
// normally when the input is handled (loaded, or refused with waymark::Error) and aborts on a broken
// invariant; crashes and sanitizer reports speak for themselves.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/base/error.hpp"
#include "core/base/json_reader.hpp"
#include "core/imports/asbuilt.hpp"
#include "core/imports/floorplan_import.hpp"
#include "core/imports/lif_import.hpp"
#include "core/model/trajectory.hpp"
#include "core/base/text_escape.hpp"
#include "core/estimation/analysis.hpp"
#include "core/exports/export_plan.hpp"
#include "core/installation/installation_list.hpp"
#include "core/project/project_file.hpp"
#include "core/sheet/plan_sheet.hpp"
#include "core/sheet/svg_sink.hpp"

namespace waymark::fuzz {

// The project loader: whatever loads serializes and loads again to the same text, and its trajectories
// generate (or are refused) with finite states.
inline void project_loader(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  project::LoadResult r;
  try {
    r = project::parse_project(text, "fuzz.json");
  } catch (const Error&) {
    return;
  }
  const std::string once = project::serialize_project(r.project);
  const std::string twice = project::serialize_project(project::parse_project(once, "again.json").project);
  if (once != twice) std::abort();
  for (const auto& spec : r.project.trajectories) {
    double length = 0.0;
    for (size_t i = 1; i < spec.waypoints.size(); ++i) length += (spec.waypoints[i].p - spec.waypoints[i - 1].p).norm();
    if (length > 2000.0) continue;  // keep each run short; the step cap itself is tested elsewhere
    try {
      const auto tr = model::generate_trajectory(spec, r.project.robot);
      for (const auto& x : tr.x)
        if (!x.allFinite()) std::abort();
    } catch (const Error&) {
    }
  }
}

// The as-built survey CSV reader: every marker it returns has finite coordinates.
inline void survey_csv(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    for (const auto& m : imports::parse_survey_csv(text, "survey.csv"))
      if (!std::isfinite(m.x) || !std::isfinite(m.y)) std::abort();
  } catch (const Error&) {
  }
}

// The floor-plan import front end: the first byte picks the file type (DXF, OBJ, PLY, STL, PNG), the rest
// is the file; it imports with finite outlines or is refused.
inline void floorplan(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return;
  static const char* const extensions[] = {".dxf", ".obj", ".ply", ".stl", ".png"};
  const char* ext = extensions[data[0] % 5];
  const auto path = std::filesystem::temp_directory_path() / ("waymark-fuzz-" + std::to_string(::getpid()) + ext);
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  imports::FloorplanImportOptions o;
  if (std::string(ext) == ".png") {
    o.pixels = Eigen::Vector4d(0, 0, 10, 0);
    o.distance_m = 1.0;
  }
  o.max_pixels = 4'000'000;
  try {
    const auto layer = imports::import_floorplan(path, o);
    for (const auto& line : layer.plan.all_outlines())
      for (const auto& p : line)
        if (!p.allFinite()) std::abort();
  } catch (const Error&) {
  }
  std::filesystem::remove(path);
}

// The LIF layout reader: the first byte picks the options (a level, a vehicle type, a width), the rest is
// the file; it imports with finite routes and zones, or is refused.
inline void lif_layout(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return;
  imports::LayoutImportOptions o;
  if (data[0] & 1) o.level = "0";
  if (data[0] & 2) o.vehicle_type = "Series_1";
  if (data[0] & 4) o.vehicle_width = 0.8;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    std::istringstream in(text);
    const auto l = imports::read_lif(base::parse_json(in, "fuzz.lif.json"), "fuzz.lif.json", o);
    for (const auto& t : l.trajectories)
      for (const auto& w : t.waypoints)
        if (!w.p.allFinite()) std::abort();
    for (const auto* zones : {&l.zones, &l.corridors})
      for (const auto& z : *zones)
        for (const auto& q : z.polygon)
          if (!q.allFinite() || !std::isfinite(z.d_max) || !(z.d_max > 0)) std::abort();
  } catch (const Error&) {
  }
}

// The ROS map reader: two bytes give the length of the YAML, the rest is the image it names (written as
// map.pgm beside it); it imports with finite outlines and rectangles, or is refused.
inline void ros_map(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return;
  const std::size_t n = std::min<std::size_t>(size - 2, data[0] | (data[1] << 8));
  const auto dir = std::filesystem::temp_directory_path() / ("waymark-fuzz-ros-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "map.yaml", std::ios::binary).write(reinterpret_cast<const char*>(data + 2), n);
  std::ofstream(dir / "map.pgm", std::ios::binary)
      .write(reinterpret_cast<const char*>(data + 2 + n), static_cast<std::streamsize>(size - 2 - n));
  imports::FloorplanImportOptions o;
  o.occupied_areas = true;
  o.max_pixels = 4'000'000;
  try {
    const auto m = imports::import_floorplan(dir / "map.yaml", o);
    for (const auto& line : m.plan.all_outlines())
      for (const auto& p : line)
        if (!p.allFinite()) std::abort();
    for (const auto& r : m.occupied)
      for (const auto& p : r)
        if (!p.allFinite()) std::abort();
  } catch (const Error&) {
  }
}

// A text XML 1.0 can hold: no control character but tab, newline and return, and every '<' opens a tag,
// a comment or a declaration, every '&' an entity.
inline bool xml_text_ok(const std::string& x) {
  for (size_t i = 0; i < x.size(); ++i) {
    const auto c = static_cast<unsigned char>(x[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') return false;
    if (c == '<' && i + 1 < x.size() && !(std::isalpha(static_cast<unsigned char>(x[i + 1])) || x[i + 1] == '/' ||
                                           x[i + 1] == '!' || x[i + 1] == '?'))
      return false;
    if (c == '&') {
      const auto semi = x.find(';', i);
      if (semi == std::string::npos || semi - i > 10) return false;
    }
  }
  return true;
}

// A DXF is pairs of lines, a group code (an integer) then its value, ending with 0 / EOF and nowhere before.
inline bool dxf_pairs_ok(const std::string& d) {
  std::istringstream in(d);
  std::string code, value;
  bool ended = false;
  while (std::getline(in, code)) {
    if (ended || !std::getline(in, value)) return false;
    size_t k = code.find_first_not_of(' ');
    if (k == std::string::npos || code.find_first_not_of("-0123456789", k) != std::string::npos) return false;
    if (std::stoi(code.substr(k)) == 0 && value == "EOF") ended = true;
  }
  return ended;
}

// Issue 45: a label, a route's name and the author (the input, split at its first two zero bytes) go into
// every text format; each stays well formed, and the CSV gives the label back as csv_field cleaned it.
inline void label_formats(const std::uint8_t* data, std::size_t size) {
  static const project::Project base = [] {
    return project::parse_project(
               R"({"format": "waymark-project", "version": 2, "name": "fuzz", "sensor": "range-bearing",
                   "bounds": [0, 0, 10, 10], "d_max": 0.5, "p_min": 0.99,
                   "robot": {"marker_size": 0.1},
                   "trajectories": [{"name": "r", "waypoints": [{"x": 1, "y": 1}, {"x": 9, "y": 1}]}],
                   "landmarks": [{"id": "L1", "x": 5, "y": 2}, {"id": "L2", "x": 3, "y": 0.5}]})",
               "fuzz.json")
        .project;
  }();
  std::string parts[3];
  for (size_t i = 0, k = 0; i < size; ++i) {
    if (data[i] == 0 && k < 2) {
      ++k;
      continue;
    }
    parts[k] += static_cast<char>(data[i]);
  }
  project::Project p = base;
  p.landmarks[0].label = parts[0];
  p.trajectories[0].name = parts[1].empty() ? "r" : parts[1];
  p.name = parts[2];
  installation::InstallationOptions io;
  io.family = "apriltag_36h11";
  const auto list = installation::installation_list(p, io);

  const auto rows = installation::parse_csv(installation::installation_csv(list));
  size_t header = 0;
  while (header < rows.size() && !rows[header].empty() && !rows[header][0].empty() && rows[header][0][0] == '#') ++header;
  if (rows.size() < header + 3) std::abort();
  size_t label_col = rows[header].size();
  for (size_t c = 0; c < rows[header].size(); ++c)
    if (rows[header][c] == "label") label_col = c;
  if (label_col == rows[header].size()) std::abort();
  for (size_t r = header + 1; r < rows.size(); ++r)
    if (rows[r].size() != rows[header].size()) std::abort();
  std::string expect = base::csv_field(parts[0]);
  if (!expect.empty() && expect.front() == '"') {  // the field as a reader gives it back
    std::string un;
    for (size_t i = 1; i + 1 < expect.size(); ++i) {
      un += expect[i];
      if (expect[i] == '"') ++i;
    }
    expect = un;
  }
  bool found = false;
  for (size_t r = header + 1; r < rows.size(); ++r) found = found || rows[r][label_col] == expect;
  if (!found) std::abort();

  const auto a = estimation::analyze(p);
  sheet::SheetOptions so;
  so.author = parts[2];
  so.revision = parts[0];
  if (!xml_text_ok(sheet::sheet_svg(sheet::build_sheet(p, &a, so)))) std::abort();
  std::vector<std::string> notes;
  if (!xml_text_ok(exports::detail::sdf_world(p, list, 4.0, {}, "w.sdf", notes))) std::abort();
  const std::string yaml = exports::localizer_map(p, list, exports::ExportFormat::apriltag_ros, {});
  for (const char c : yaml)
    if (static_cast<unsigned char>(c) < 0x20 && c != '\n') std::abort();
  const auto scratch =
      std::filesystem::temp_directory_path() / ("waymark-fuzz-dxf-" + std::to_string(::getpid()) + ".dxf");
  const std::string dxf = exports::detail::plan_dxf(p, list, {}, scratch, "plan.dxf");
  std::filesystem::remove(scratch);
  if (!dxf_pairs_ok(dxf)) std::abort();
}

}  // namespace waymark::fuzz
