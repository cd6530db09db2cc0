// DXF for CAD through dxflib: the scene's world geometry, one CAD layer per scene layer, in metres or
// millimetres ($INSUNITS says which). Screen-space items (grid labels, legend, scale bar) have no place in
// a drawing and are left out. Each marker is an INSERT of the block MARKER (a square of the marker's side
// with a point on its top edge, turned so that the point faces where the printed image's top edge faces,
// at Z = its mounting height) with the attributes a schedule is pulled from: ID (its number on the plan),
// CODE, FAMILY, HEIGHT and SIZE (in the drawing's units), YAW (deg, the localizer maps' yaw), FACE (DOWN
// or UP), NAME (the landmark id) and LABEL. The header's extents
// and the active viewport frame the drawing, so a CAD program opens onto it.
#include <dxflib/dl_dxf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <sstream>

#include "core/base/error.hpp"
#include "core/base/text_escape.hpp"
#include "core/exports/export_plan.hpp"
#include "core/scene/build.hpp"
#include "core/scene/input.hpp"

namespace waymark::exports::detail {
namespace {

struct CadLayer {
  scene::LayerId id;
  const char* name;
  int color;  // AutoCAD colour index
};

constexpr CadLayer cad_layers[] = {{scene::LayerId::floorplan, "FLOORPLAN", 8},
                                   {scene::LayerId::regions, "ZONES", 30},
                                   {scene::LayerId::fov, "FOV", 4},
                                   {scene::LayerId::trajectories, "ROUTES", 5},
                                   {scene::LayerId::landmarks, "MARKERS", 1}};

constexpr double marker_radius = 0.10, text_height = 0.20;  // m: readable at 1:100 when plotted

class Writer {
 public:
  Writer(DL_Dxf& dxf, DL_WriterA& dw, double k) : dxf_(dxf), dw_(dw), k_(k) {}

  void items(const std::vector<scene::Item>& items, const char* layer) {
    const DL_Attributes attr(layer, 256, -1, "BYLAYER", 1.0);  // colour and line type by layer
    for (const auto& it : items) std::visit([&](const auto& x) { put(x, attr); }, it);
  }

 private:
  void polyline(const std::vector<scene::Point>& pts, bool closed, const DL_Attributes& a) {
    if (pts.size() < 2) return;
    dxf_.writePolyline(dw_, DL_PolylineData(static_cast<int>(pts.size()), 0, 0, closed ? 1 : 0), a);
    for (const auto& q : pts) dxf_.writeVertex(dw_, DL_VertexData(k_ * q.x(), k_ * q.y(), 0.0, 0.0));
    dxf_.writePolylineEnd(dw_);
  }
  void put(const scene::Polyline& l, const DL_Attributes& a) {
    if (l.space == scene::Space::world) polyline(l.points, l.closed, a);
  }
  void put(const scene::Polygon& g, const DL_Attributes& a) {
    if (g.space == scene::Space::world) polyline(g.points, true, a);
  }
  void put(const scene::Ellipse& e, const DL_Attributes& a) {
    if (!(e.semi_major > 0)) return;
    const double ratio = e.semi_minor / e.semi_major;
    dxf_.writeEllipse(dw_,
                      DL_EllipseData(k_ * e.centre.x(), k_ * e.centre.y(), 0.0, k_ * e.semi_major * std::cos(e.angle),
                                     k_ * e.semi_major * std::sin(e.angle), 0.0, ratio, 0.0, 2 * M_PI),
                      a);
  }
  void put(const scene::Circle& c, const DL_Attributes& a) {
    if (c.space == scene::Space::world && c.radius > 0)
      dxf_.writeCircle(dw_, DL_CircleData(k_ * c.centre.x(), k_ * c.centre.y(), 0.0, k_ * c.radius), a);
  }
  // Landmark symbols are the MARKER inserts; route arrows and failure crosses are screen decoration.
  void put(const scene::Marker&, const DL_Attributes&) {}
  // A raster plan is the architect's drawing already: CAD users reference the original, not a copy.
  void put(const scene::Picture&, const DL_Attributes&) {}
  void put(const scene::Text& t, const DL_Attributes& a) {
    if (t.space != scene::Space::world || t.text.empty()) return;
    // The pixel offset has no meaning in metres: text goes beside its point, above right or below.
    const bool below = t.offset.y() > 0;
    const double x = k_ * (t.position.x() + (below ? 0.0 : 1.2 * marker_radius));
    const double y = k_ * (t.position.y() + (below ? -(marker_radius + text_height) : 1.2 * marker_radius));
    const double h = k_ * text_height;
    dxf_.writeText(dw_, DL_TextData(x, y, 0.0, x, y, 0.0, h, 1.0, 0, 0, 0, base::dxf_text(t.text), "standard", 0.0), a);
  }

  DL_Dxf& dxf_;
  DL_WriterA& dw_;
  double k_;  // drawing units per metre
};

// The viewport a CAD program opens onto: the drawing's box with a margin, instead of dxflib's fixed one.
void active_viewport(DL_WriterA& dw, const Eigen::Vector4d& box) {
  dw.table("VPORT", 1, 8);
  dw.dxfString(0, "VPORT");
  dw.handle();
  dw.dxfString(100, "AcDbSymbolTableRecord");
  dw.dxfString(100, "AcDbViewportTableRecord");
  dw.dxfString(2, "*Active");
  dw.dxfInt(70, 0);
  dw.coord(10, 0.0, 0.0);
  dw.coord(11, 1.0, 1.0);
  dw.coord(12, 0.5 * (box[0] + box[2]), 0.5 * (box[1] + box[3]));
  dw.coord(13, 0.0, 0.0);
  dw.coord(14, 1.0, 1.0);
  dw.coord(15, 1.0, 1.0);
  dw.dxfReal(16, 0.0), dw.dxfReal(26, 0.0), dw.dxfReal(36, 1.0);  // view direction: from above
  dw.dxfReal(17, 0.0), dw.dxfReal(27, 0.0), dw.dxfReal(37, 0.0);
  const double w = box[2] - box[0], h = box[3] - box[1];
  const double aspect = 1.5;  // a landscape window; the height is what frames the drawing
  dw.dxfReal(40, 1.1 * std::max(h, w / aspect));
  dw.dxfReal(41, aspect);
  dw.dxfReal(42, 50.0);
  dw.dxfReal(43, 0.0), dw.dxfReal(44, 0.0), dw.dxfReal(50, 0.0), dw.dxfReal(51, 0.0);
  dw.dxfInt(71, 0), dw.dxfInt(72, 100), dw.dxfInt(73, 1), dw.dxfInt(74, 3);
  dw.dxfInt(75, 0), dw.dxfInt(76, 0), dw.dxfInt(77, 0), dw.dxfInt(78, 0);
  dw.tableEnd();
}

struct Attribute {
  const char* tag;
  std::string value;
  bool visible;
  double dx, dy;  // m from the marker's centre, where a visible one is printed
};

std::vector<Attribute> marker_attributes(const installation::InstallationRow& r,
                                         const installation::InstallationList& list, double size, double k) {
  auto num = [](double v, int digits) {
    std::string s(static_cast<size_t>(std::snprintf(nullptr, 0, "%.*f", digits, v)), '\0');
    std::snprintf(s.data(), s.size() + 1, "%.*f", digits, v);
    return s;
  };
  const double off = 0.5 * size + 0.05;
  const int digits = k == 1.0 ? 3 : 0;  // millimetre precision in either unit
  return {{"ID", std::to_string(r.number), true, off, off},
          {"CODE", r.code >= 0 ? std::to_string(r.code) : "", true, off, -off - text_height},
          {"FAMILY", list.family, false, 0, 0},
          {"HEIGHT", r.height ? num(k * *r.height, digits) : "", false, 0, 0},
          {"SIZE", list.marker_size ? num(k * *list.marker_size, digits) : "", false, 0, 0},
          {"YAW", num(installation::degrees(r.yaw), 3), false, 0, 0},
          {"FACE", r.facing == installation::Facing::down ? "DOWN" : r.facing == installation::Facing::up ? "UP" : "VERTICAL", false, 0, 0},
          {"NAME", r.id, false, 0, 0},
          {"LABEL", r.label, false, 0, 0}};
}

// ATTDEF (in the block) and ATTRIB (after an INSERT) share their text part.
void attribute_text(DL_WriterA& dw, const char* type, const char* layer, double x, double y, double z, double h,
                    const std::string& value, const char* tag, bool visible) {
  dw.entity(type);
  dw.dxfString(100, "AcDbEntity");
  dw.dxfString(8, layer);
  dw.dxfString(100, "AcDbText");
  dw.coord(10, x, y, z);
  dw.dxfReal(40, h);
  dw.dxfString(1, base::dxf_text(value));
  dw.dxfString(7, "standard");
  dw.dxfString(100, std::string(type) == "ATTDEF" ? "AcDbAttributeDefinition" : "AcDbAttribute");
  if (std::string(type) == "ATTDEF") dw.dxfString(3, tag);  // the prompt
  dw.dxfString(2, tag);
  dw.dxfInt(70, visible ? 0 : 1);
}

void marker_block(DL_Dxf& dxf, DL_WriterA& dw) {
  dxf.writeBlock(dw, DL_BlockData("MARKER", 2, 0.0, 0.0, 0.0));  // 2: has attributes
  const DL_Attributes by_block("0", 0, -1, "BYBLOCK", 1.0);
  // A unit square (scaled to the marker's side by the INSERT) with a point on its top edge (+y: the top of
  // the printed image) and a cross at its centre: it looks different at every quarter turn.
  dxf.writePolyline(dw, DL_PolylineData(5, 0, 0, 1), by_block);
  for (const auto& [x, y] : {std::pair{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {0.0, 0.8}, {-0.5, 0.5}})
    dxf.writeVertex(dw, DL_VertexData(x, y, 0.0, 0.0));
  dxf.writePolylineEnd(dw);
  dxf.writeLine(dw, DL_LineData(-0.5, 0.0, 0.0, 0.5, 0.0, 0.0), by_block);
  dxf.writeLine(dw, DL_LineData(0.0, -0.5, 0.0, 0.0, 0.5, 0.0), by_block);
  for (const char* tag : {"ID", "CODE", "FAMILY", "HEIGHT", "SIZE", "YAW", "FACE", "NAME", "LABEL"})
    attribute_text(dw, "ATTDEF", "0", 0.6, 0.6, 0.0, 0.2, "", tag,
                   tag == std::string("ID") || tag == std::string("CODE"));
  dxf.writeEndBlock(dw, "MARKER");
}

void marker_insert(DL_WriterA& dw, const installation::InstallationRow& r, const installation::InstallationList& list,
                   double size, double k) {
  const double z = r.z;  // the face's centre, as in every document
  dw.entity("INSERT");
  dw.dxfString(100, "AcDbEntity");
  dw.dxfString(8, "MARKERS");
  dw.dxfString(100, "AcDbBlockReference");
  dw.dxfInt(66, 1);  // attributes follow
  dw.dxfString(2, "MARKER");
  dw.coord(10, k * r.x, k * r.y, k * z);
  dw.dxfReal(41, k * size), dw.dxfReal(42, k * size), dw.dxfReal(43, k * size);
  // The block's +y is the image's top edge: turned to where the top edge faces on the plan.
  dw.dxfReal(50, installation::degrees(installation::top_edge(r) - 0.5 * M_PI));
  for (const auto& a : marker_attributes(r, list, size, k))
    attribute_text(dw, "ATTRIB", "MARKERS", k * (r.x + a.dx), k * (r.y + a.dy), k * z, k * text_height, a.value, a.tag,
                   a.visible);
  dw.entity("SEQEND");
  dw.dxfString(100, "AcDbEntity");
  dw.dxfString(8, "MARKERS");
}

// dxflib writes the OBJECTS section without owners (group 330), which a reader repairs on every load
// (ezdxf's audit: 13 fixes). The owner of each object is the dictionary that lists it (groups 350, 360,
// and 340 for a default entry); the root dictionary's is 0. Written right after the object's handle (5),
// where the DXF reference puts it.
std::string with_object_owners(const std::string& dxf) {
  std::vector<std::pair<std::string, std::string>> g;  // (code, value), the lines as written
  std::istringstream in(dxf);
  for (std::string code, value; std::getline(in, code) && std::getline(in, value);) g.emplace_back(code, value);
  auto trimmed = [](const std::string& s) {
    const auto a = s.find_first_not_of(" \r"), b = s.find_last_not_of(" \r");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  };
  size_t begin = 0, end = 0;
  for (size_t i = 0; i + 1 < g.size(); ++i)
    if (trimmed(g[i].first) == "2" && trimmed(g[i].second) == "OBJECTS") begin = i + 1;
  if (!begin) return dxf;
  for (end = begin; end < g.size() && !(trimmed(g[end].first) == "0" && trimmed(g[end].second) == "ENDSEC"); ++end) {
  }
  std::map<std::string, std::string> owner;
  std::string handle, type, root;  // root: the first object, the named-object dictionary
  for (size_t i = begin; i < end; ++i) {
    const std::string c = trimmed(g[i].first), v = trimmed(g[i].second);
    if (c == "0") type = v, handle.clear();
    if (c == "5") handle = v, root = root.empty() ? v : root;
    if ((c == "350" || c == "360" || c == "340") && type.find("DICTIONARY") != std::string::npos && !handle.empty())
      owner.emplace(v, handle);
  }
  std::string out;
  for (size_t i = 0; i < g.size(); ++i) {
    out += g[i].first + "\n" + g[i].second + "\n";
    if (i < begin || i >= end || trimmed(g[i].first) != "5") continue;
    if (i + 1 < g.size() && trimmed(g[i + 1].first) == "330") continue;
    const std::string h = trimmed(g[i].second);
    const auto o = owner.find(h);
    out += "330\n" + (h == root ? std::string("0") : o != owner.end() ? o->second : root) + "\n";
  }
  return out;
}

// `box` and `top` (the highest marker's height) in drawing units.
void drawing_header(DL_Dxf& dxf, DL_WriterA& dw, const Eigen::Vector4d& box, double top, bool millimetres) {
  dxf.writeHeader(dw);
  // AC1015's text is in this code page; base::dxf_text writes what it lacks as \U+XXXX.
  dw.dxfString(9, "$DWGCODEPAGE");
  dw.dxfString(3, "ANSI_1252");
  dw.dxfString(9, "$INSUNITS");
  dw.dxfInt(70, millimetres ? 4 : 6);
  dw.dxfString(9, "$MEASUREMENT");
  dw.dxfInt(70, 1);  // metric
  dw.dxfString(9, "$EXTMIN");
  dw.coord(10, box[0], box[1], 0.0);
  dw.dxfString(9, "$EXTMAX");
  dw.coord(10, box[2], box[3], top);
  dw.dxfString(9, "$LIMMIN");
  dw.coord(10, box[0], box[1]);
  dw.dxfString(9, "$LIMMAX");
  dw.coord(10, box[2], box[3]);
  dw.sectionEnd();
}

void drawing_tables(DL_Dxf& dxf, DL_WriterA& dw, const Eigen::Vector4d& box) {
  dw.sectionTables();
  active_viewport(dw, box);
  dw.tableLinetypes(3);
  dxf.writeLinetype(dw, DL_LinetypeData("BYBLOCK", "BYBLOCK", 0, 0, 0.0));
  dxf.writeLinetype(dw, DL_LinetypeData("BYLAYER", "BYLAYER", 0, 0, 0.0));
  dxf.writeLinetype(dw, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
  dw.tableEnd();
  dw.tableLayers(static_cast<int>(std::size(cad_layers)) + 1);
  dxf.writeLayer(dw, DL_LayerData("0", 0), DL_Attributes("", 7, 100, "CONTINUOUS", 1.0));
  for (const auto& l : cad_layers)
    dxf.writeLayer(dw, DL_LayerData(l.name, 0), DL_Attributes("", l.color, 100, "CONTINUOUS", 1.0));
  dw.tableEnd();
  dw.tableStyle(1);
  dxf.writeStyle(dw, DL_StyleData("standard", 0, 0.0, 1.0, 0.0, 0, text_height, "txt", ""));
  dw.tableEnd();
  dxf.writeView(dw);
  dxf.writeUcs(dw);
  dw.tableAppid(1);
  dxf.writeAppid(dw, "ACAD");
  dw.tableEnd();
  dxf.writeDimStyle(dw, 0.1, 0.1, 0.1, 0.1, text_height);
  dxf.writeBlockRecord(dw);
  dxf.writeBlockRecord(dw, "MARKER");
  dw.tableEnd();
  dw.sectionEnd();
}

void drawing_blocks(DL_Dxf& dxf, DL_WriterA& dw) {
  dw.sectionBlocks();
  dxf.writeBlock(dw, DL_BlockData("*Model_Space", 0, 0.0, 0.0, 0.0));
  dxf.writeEndBlock(dw, "*Model_Space");
  dxf.writeBlock(dw, DL_BlockData("*Paper_Space", 0, 0.0, 0.0, 0.0));
  dxf.writeEndBlock(dw, "*Paper_Space");
  dxf.writeBlock(dw, DL_BlockData("*Paper_Space0", 0, 0.0, 0.0, 0.0));
  dxf.writeEndBlock(dw, "*Paper_Space0");
  marker_block(dxf, dw);
  dw.sectionEnd();
}

// The drawing dxflib wrote to `tmp`, read back whole.
std::string written_drawing(const std::filesystem::path& tmp, const std::filesystem::path& out) {
  std::string text;
  {
    std::ifstream in(tmp, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  // dxflib's stream does not say when a write fails (a full disk): a drawing without its end is cut short.
  const std::string end = "\nEOF\n";
  if (text.size() < end.size() || text.compare(text.size() - end.size(), end.size(), end) != 0)
    throw Error(out.string() + ": write failed (the drawing was cut short: is the disk full?); the old file is "
                "untouched");
  return text;
}

}  // namespace

std::string plan_dxf(const project::Project& p, const installation::InstallationList& list, const DxfOptions& o,
                     const std::filesystem::path& scratch, const std::filesystem::path& out) {
  const std::filesystem::path& tmp = scratch;
  const double k = o.millimetres ? 1000.0 : 1.0;
  scene::SceneInput in = scene::input_from_project(p, nullptr);
  scene::LayerSet layers = scene::LayerSet::none();
  for (const auto& l : cad_layers)
    if (l.id != scene::LayerId::fov || o.fov) layers.set(l.id);
  layers.set(scene::LayerId::landmarks, false);  // the MARKER inserts instead
  scene::Scene s = scene::build_scene(in, scene::View{}, layers);
  const double size = list.marker_size.value_or(2 * marker_radius);  // drawn at 20 cm when no size is known
  Eigen::Vector4d box = scene::content_bounds(in);
  double top = 0.0;
  for (const auto& r : list.rows) {
    box[0] = std::min(box[0], r.x - size), box[1] = std::min(box[1], r.y - size);
    box[2] = std::max(box[2], r.x + size), box[3] = std::max(box[3], r.y + size);
    top = std::max(top, r.height.value_or(0.0));
  }
  box *= k;

  DL_Dxf dxf;
  std::unique_ptr<DL_WriterA> dw(dxf.out(tmp.c_str(), DL_Codes::AC1015));
  if (!dw) throw Error(tmp.string() + ": cannot open for writing");
  // The DXF boilerplate a reader (LibreCAD, AutoCAD) expects: header, tables, blocks, then the entities.
  drawing_header(dxf, *dw, box, k * top, o.millimetres);
  drawing_tables(dxf, *dw, box);
  drawing_blocks(dxf, *dw);
  dw->sectionEntities();
  Writer w(dxf, *dw, k);
  for (const auto& layer : s.layers)
    for (const auto& l : cad_layers)
      if (l.id == layer.id) w.items(layer.items, l.name);
  for (const auto& r : list.rows) marker_insert(*dw, r, list, size, k);
  dw->sectionEnd();
  dxf.writeObjects(*dw);
  dxf.writeObjectsEnd(*dw);
  dw->dxfEOF();
  dw->close();
  dw.reset();
  return with_object_owners(written_drawing(tmp, out));
}

}  // namespace waymark::exports::detail
