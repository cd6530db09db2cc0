// Models through assimp: every mesh in world orientation, cut at a height (walls -> outlines) or, for
// line drawings, projected as they are.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include "core/base/error.hpp"
#include "core/base/json_reader.hpp"
#include "core/base/progress.hpp"
#include "core/imports/floorplan_import.hpp"

namespace waymark::imports::detail {
namespace {

using Vec2 = Eigen::Vector2d;
using Segment = std::pair<Vec2, Vec2>;

// assimp's progress callback: forwards progress and aborts the read when the token is set.
class Progress : public Assimp::ProgressHandler {
 public:
  Progress(const base::CancelToken* cancel, const base::ProgressFn& fn) : cancel_(cancel), fn_(fn) {}
  bool Update(float percentage) override {
    if (fn_) fn_({"reading", percentage < 0 ? -1.0 : 0.8 * std::clamp<double>(percentage, 0, 1), "reading the model"});
    return !(cancel_ && cancel_->cancelled());
  }

 private:
  const base::CancelToken* cancel_;
  const base::ProgressFn& fn_;
};

struct Mesh3 {
  std::vector<Eigen::Vector3d> v;  // plan x, plan y, height (model units)
  const aiMesh* mesh = nullptr;
};

// The vertex in plan axes: for y-up models (assimp's convention) the plan is (x, -z), for z-up (x, y).
Eigen::Vector3d plan_axes(const aiVector3D& p, bool z_up) {
  return z_up ? Eigen::Vector3d(p.x, p.y, p.z) : Eigen::Vector3d(p.x, -p.z, p.y);
}

void collect(const aiScene* s, const aiNode* n, const aiMatrix4x4& parent, bool z_up, std::vector<Mesh3>& out) {
  const aiMatrix4x4 t = parent * n->mTransformation;  // INSERTs (blocks) arrive as instanced nodes
  for (unsigned i = 0; i < n->mNumMeshes; ++i) {
    Mesh3 m;
    m.mesh = s->mMeshes[n->mMeshes[i]];
    m.v.reserve(m.mesh->mNumVertices);
    for (unsigned k = 0; k < m.mesh->mNumVertices; ++k) m.v.push_back(plan_axes(t * m.mesh->mVertices[k], z_up));
    out.push_back(std::move(m));
  }
  for (unsigned i = 0; i < n->mNumChildren; ++i) collect(s, n->mChildren[i], t, z_up, out);
}

// The segment where a triangle crosses the plane h = cut, if it does.
bool cut_triangle(const std::array<Eigen::Vector3d, 3>& t, double cut, Segment& seg) {
  std::array<Vec2, 2> hits;
  int n = 0;
  for (int i = 0; i < 3 && n < 2; ++i) {
    const auto& a = t[i];
    const auto& b = t[(i + 1) % 3];
    const double da = a.z() - cut, db = b.z() - cut;
    if ((da < 0) == (db < 0)) continue;  // both on one side (a vertex exactly on the plane counts as above)
    const double s = da / (da - db);
    hits[n++] = (a + s * (b - a)).head<2>();
  }
  if (n < 2 || (hits[0] - hits[1]).norm() < 1e-12) return false;
  seg = {hits[0], hits[1]};
  return true;
}

// Edges used by one triangle only: the outline of a flat (2-D) mesh seen from above.
void boundary_edges(const Mesh3& m, std::vector<Segment>& out) {
  std::map<std::pair<unsigned, unsigned>, int> count;
  for (unsigned f = 0; f < m.mesh->mNumFaces; ++f) {
    const aiFace& face = m.mesh->mFaces[f];
    for (unsigned k = 0; k < face.mNumIndices && face.mNumIndices >= 3; ++k) {
      unsigned a = face.mIndices[k], b = face.mIndices[(k + 1) % face.mNumIndices];
      ++count[{std::min(a, b), std::max(a, b)}];
    }
  }
  for (const auto& [e, c] : count)
    if (c == 1) out.emplace_back(m.v[e.first].head<2>(), m.v[e.second].head<2>());
}

// An ASCII DXF ends with the group "0" / "EOF"; a file cut short (a copy or download that stopped)
// lacks it, and assimp would import the part before the cut without a word.
bool dxf_truncated(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char buf[64] = {};
  in.read(buf, 18);
  if (std::string_view(buf, static_cast<size_t>(in.gcount())) == "AutoCAD Binary DXF") return false;  // own framing
  in.clear();
  in.seekg(0, std::ios::end);
  const std::streamoff n = std::min<std::streamoff>(in.tellg(), sizeof buf);
  in.seekg(-n, std::ios::end);
  in.read(buf, n);
  std::istringstream lines(std::string(buf, static_cast<size_t>(in.gcount())));
  std::string last, before;
  for (std::string w; lines >> w;) before = std::move(last), last = std::move(w);
  return last != "EOF" || before != "0";
}

std::string lower_extension(const std::filesystem::path& f) {
  std::string e = f.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

// An ASCII DXF's (group code, value) pairs in order, both trimmed; `f` returns false to stop early.
template <class F>
void for_each_dxf_group(const std::filesystem::path& file, F f) {
  std::ifstream in(file);
  auto trim = [](std::string& s) {
    s.erase(0, s.find_first_not_of(" \t\r"));
    s.erase(s.find_last_not_of(" \t\r") + 1);
  };
  for (std::string code, value; std::getline(in, code) && std::getline(in, value);) {
    trim(code);
    trim(value);
    if (!f(code, value)) return;
  }
}

// Every coordinate (group codes 10 to 39) a number: assimp reads "nan" as 0 and the LWPOLYLINE reader
// would drop the vertex, either of which draws a wrong plan in silence.
void dxf_check_coordinates(const std::filesystem::path& file) {
  long line = 0;
  for_each_dxf_group(file, [&](const std::string& code, const std::string& value) {
    line += 2;
    char* end = nullptr;
    const long c = std::strtol(code.c_str(), &end, 10);
    if (end == code.c_str() || *end != '\0' || c < 10 || c > 39) return true;
    const double v = std::strtod(value.c_str(), &end);
    if (end == value.c_str() || *end != '\0' || !std::isfinite(v))
      throw Error(file.string() + ": line " + std::to_string(line) + ": coordinate (group " + code + ") \"" + value +
                  "\" is not a finite number; nothing was imported");
    return true;
  });
}

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

// LWPOLYLINE entities of the ENTITIES section as plan segments (assimp 5.2 does not read them). Group
// codes: 70 flags (bit 1 closed), each 10 starts a vertex with its 20; a 42 bulge makes an arc segment,
// drawn straight and counted in `bulges`.
using LayerSegments = std::map<std::string, std::vector<Segment>>;  // by layer name, upper case

LayerSegments dxf_lwpolylines(const std::filesystem::path& file, int& bulges,
                              const std::function<bool(const std::string&)>& wanted) {
  LayerSegments by_layer;
  std::string layer;
  bool entities = false, in_lw = false, closed = false;
  std::vector<Vec2> pts;
  auto flush = [&] {
    if (in_lw && pts.size() >= 2 && wanted(layer)) {
      auto& segs = by_layer[upper(layer)];
      for (size_t i = 0; i + 1 < pts.size(); ++i) segs.emplace_back(pts[i], pts[i + 1]);
      if (closed && pts.size() > 2) segs.emplace_back(pts.back(), pts.front());
    }
    pts.clear();
    layer.clear();
    in_lw = closed = false;
  };
  auto number = [](const std::string& s, double& out) {
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end != s.c_str() && std::isfinite(out);
  };
  for_each_dxf_group(file, [&](const std::string& code, const std::string& value) {
    if (code == "0") {
      flush();
      in_lw = entities && value == "LWPOLYLINE";
      if (value == "ENDSEC") entities = false;
      return true;
    }
    if (code == "2" && value == "ENTITIES") entities = true;
    if (!in_lw) return true;
    double v = 0.0;
    if (code == "8")
      layer = value;
    else if (code == "70" && number(value, v))
      closed = (static_cast<long>(v) & 1) != 0;
    else if (code == "10" && number(value, v))
      pts.emplace_back(v, 0.0);
    else if (code == "20" && !pts.empty() && number(value, v))
      pts.back().y() = v;
    else if (code == "42" && number(value, v) && v != 0.0)
      ++bulges;
    return true;
  });
  flush();
  return by_layer;
}

// DXF entities assimp skips, counted so the user is told what did not come through.
std::vector<std::string> dxf_unread_entities(const std::filesystem::path& file) {
  std::map<std::string, int> skipped;
  static const std::array<const char*, 9> names{"ARC",   "CIRCLE", "ELLIPSE",   "SPLINE", "TEXT",
                                                "MTEXT", "HATCH",  "DIMENSION", "SOLID"};
  for_each_dxf_group(file, [&](const std::string& code, const std::string& value) {
    if (code == "0")
      for (const char* n : names)
        if (value == n) ++skipped[n];
    return true;
  });
  std::vector<std::string> notes;
  for (const auto& [n, c] : skipped)
    notes.push_back("DXF: " + std::to_string(c) + " " + n + " entit" + (c == 1 ? "y" : "ies") +
                    " not read (LINE, POLYLINE, LWPOLYLINE, 3DFACE and INSERT are)");
  return notes;
}

// The header's $INSUNITS: 0 unitless, 1 inch, 2 ft, 4 mm, 5 cm, 6 m (and rarer ones); none when absent.
std::optional<int> dxf_insunits(const std::filesystem::path& file) {
  std::optional<int> units;
  bool next = false;
  for_each_dxf_group(file, [&](const std::string& code, const std::string& value) {
    if (code == "0" && value == "ENDSEC") return false;  // the header is over
    if (code == "9") {
      next = value == "$INSUNITS";
    } else if (next && code == "70") {
      char* end = nullptr;
      const long u = std::strtol(value.c_str(), &end, 10);
      if (end != value.c_str()) units = static_cast<int>(u);
      return false;
    }
    return true;
  });
  return units;
}

// The units to read a model in, with a note where the file and the user disagree or the file says nothing.
std::string model_units(const std::filesystem::path& file, bool dxf, const std::string& asked,
                        std::vector<std::string>& notes) {
  if (!dxf) return asked == "auto" ? "m" : asked;
  static const std::map<int, std::string> insunits = {{1, "inch"}, {2, "ft"}, {4, "mm"}, {5, "cm"}, {6, "m"}};
  const auto u = dxf_insunits(file);
  const auto it = u ? insunits.find(*u) : insunits.end();
  if (asked != "auto") {
    if (it != insunits.end() && it->second != asked)
      notes.push_back("DXF: its header says " + it->second + " ($INSUNITS " + std::to_string(*u) + "); read in " +
                      asked + " as asked");
    return asked;
  }
  if (it != insunits.end()) return it->second;
  notes.push_back(
      u ? "DXF: $INSUNITS " + std::to_string(*u) + " is no unit Waymark reads; read as metres (give --units)"
        : "DXF: the header has no $INSUNITS; read as metres (give --units mm if it is drawn in millimetres)");
  return "m";
}

// Which way is up: asked, or by the format. assimp turns DXF, IFC, OBJ, glTF, FBX, Collada into its y-up frame;
// STL, PLY, OFF and 3MF carry no convention and come from CAD or scanners, which are z-up.
bool z_is_up(const std::string& up, const std::string& ext) {
  if (up == "auto") return ext == ".stl" || ext == ".ply" || ext == ".off" || ext == ".3mf";
  if (up != "y" && up != "z") throw Error("floor plan: --up must be auto, y or z, got \"" + up + "\"");
  return up == "z";
}

// A DXF's layers to read: those asked for; by default all, but of a drawing Waymark wrote only its floor plan,
// and not the frozen or switched-off ones (an old layout kept in the file) unless asked for by name.
struct DxfLayers {
  std::set<std::string> asked, hidden;  // upper case
  std::vector<std::string> notes;
  std::map<std::string, int> counts;
  bool wanted(const std::string& layer) const {
    return asked.empty() ? !hidden.count(upper(layer)) : asked.count(upper(layer)) > 0;
  }
};

DxfLayers choose_layers(const std::filesystem::path& file, bool dxf, const FloorplanImportOptions& o) {
  DxfLayers d;
  for (const auto& n : o.layers) d.asked.insert(upper(n));
  if (!dxf) return d;
  d.counts = dxf_layer_counts(file);
  std::set<std::string> present;
  for (const auto& [n, c] : d.counts) present.insert(upper(n));
  std::string all;
  for (const auto& [n, c] : d.counts) all += (all.empty() ? "" : ", ") + n + " (" + std::to_string(c) + ")";
  for (const auto& n : o.layers)
    if (!present.count(upper(n)))
      throw Error(file.string() + ": no layer \"" + n + "\" in the DXF; its layers: " + (all.empty() ? "none" : all));
  if (d.asked.empty() && present.count("FLOORPLAN") && present.count("ROUTES") && present.count("MARKERS")) {
    d.asked.insert("FLOORPLAN");
    d.notes.push_back("DXF: a Waymark drawing: only its FLOORPLAN layer read (give --layers for others)");
  }
  if (!d.asked.empty()) return d;
  std::string skipped;
  int entities = 0;
  for (const auto& [name, why] : dxf_hidden_layers(file)) {
    d.hidden.insert(upper(name));
    const auto c = d.counts.find(name);
    if (c == d.counts.end()) continue;
    skipped += (skipped.empty() ? "" : ", ") + name + " (" + why + ")";
    entities += c->second;
  }
  if (!skipped.empty())
    d.notes.push_back("DXF: hidden layers skipped: " + skipped + ", " + std::to_string(entities) +
                      " entities (name them in --layers to read them)");
  return d;
}

// The scene's meshes of the wanted layers (assimp names each DXF mesh after its layer), every vertex a number
// within the coordinates a project can hold, so no NaN reaches the plan.
std::vector<Mesh3> wanted_meshes(const std::filesystem::path& file, const aiScene* scene, bool z_up, bool dxf,
                                 const DxfLayers& layers, double unit) {
  std::vector<Mesh3> meshes;
  if (scene && scene->mRootNode) collect(scene, scene->mRootNode, aiMatrix4x4(), z_up, meshes);
  if (dxf)
    std::erase_if(meshes, [&](const Mesh3& m) { return !layers.wanted(m.mesh->mName.C_Str()); });
  for (const auto& m : meshes)
    for (size_t k = 0; k < m.v.size(); ++k)
      if (!m.v[k].allFinite() || m.v[k].cwiseAbs().maxCoeff() * unit > base::max_coordinate)
        throw Error(file.string() + ": mesh \"" + std::string(m.mesh->mName.C_Str()) + "\", vertex " +
                    std::to_string(k + 1) + ": " +
                    (m.v[k].allFinite() ? "farther than 1,000 km from the origin" : "not a number (NaN or infinite)") +
                    "; nothing was imported");
  return meshes;
}

// The meshes from above, added to `by_layer` (a drawing's layers are its own; a model is one layer of walls):
// lines projected, triangles cut at `cut`, and flat meshes (a floor slab, 3DFACEs) by their outline.
void cut_meshes(const std::vector<Mesh3>& meshes, bool dxf, double cut, double height_m, double unit,
                LayerSegments& by_layer, const base::CancelToken* cancel, const base::ProgressFn& progress) {
  for (size_t i = 0; i < meshes.size(); ++i) {
    base::check(cancel);
    if (progress) progress({"cutting", 0.8 + 0.15 * double(i) / double(meshes.size()), "cutting the model"});
    const auto& m = meshes[i];
    auto& segs = by_layer[dxf ? upper(m.mesh->mName.C_Str()) : std::string("model")];
    std::vector<Segment> cut_segs;
    for (unsigned f = 0; f < m.mesh->mNumFaces; ++f) {
      const aiFace& face = m.mesh->mFaces[f];
      if (face.mNumIndices == 2) {  // a line of a drawing: projected
        segs.emplace_back(m.v[face.mIndices[0]].head<2>(), m.v[face.mIndices[1]].head<2>());
      } else if (face.mNumIndices == 3 && height_m > 1e-6) {
        Segment s;
        if (cut_triangle({m.v[face.mIndices[0]], m.v[face.mIndices[1]], m.v[face.mIndices[2]]}, cut, s))
          cut_segs.push_back(s);
      }
    }
    if (!cut_segs.empty()) {
      segs.insert(segs.end(), cut_segs.begin(), cut_segs.end());
    } else if (m.mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) {
      // Flat meshes or ones entirely above or below the cut: their outline from above, so a 2-D plan made of
      // faces still shows.
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const auto& v : m.v) lo = std::min(lo, v.z()), hi = std::max(hi, v.z());
      if ((hi - lo) * unit < 0.05) boundary_edges(m, segs);
    }
  }
  std::erase_if(by_layer, [](const auto& entry) { return entry.second.empty(); });
}

}  // namespace

void import_model(const std::filesystem::path& file, const FloorplanImportOptions& o, project::Floorplan& l,
                  const base::CancelToken* cancel, const base::ProgressFn& progress) {
  const std::string ext = lower_extension(file);
  const bool dxf = ext == ".dxf";
  std::vector<std::string> unit_notes;
  const std::string units = model_units(file, dxf, o.units, unit_notes);
  const double unit = metres_per_unit(units);
  const bool z_up = z_is_up(o.up, ext);

  if (dxf && dxf_truncated(file))
    throw Error(file.string() +
                ": the DXF is truncated (it does not end with EOF); nothing was imported: copy or "
                "export the file again");
  if (dxf) dxf_check_coordinates(file);
  Assimp::Importer importer;
  importer.SetProgressHandler(new Progress(cancel, progress));  // the importer owns and deletes it
  // Joined vertices make shared triangle edges share indices (boundary detection); no triangulation of
  // lines: aiProcess_Triangulate leaves line and point primitives alone.
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  base::check(cancel);
  const DxfLayers layers = choose_layers(file, dxf, o);
  int bulges = 0;
  const LayerSegments lw =
      dxf ? dxf_lwpolylines(file, bulges, [&](const std::string& n) { return layers.wanted(n); }) : LayerSegments{};
  // A drawing of LWPOLYLINEs alone is "no 3d data" to assimp, and still a plan.
  if ((!scene || !scene->mRootNode) && lw.empty())
    throw Error(file.string() + ": cannot read this floor plan: " + importer.GetErrorString());

  const std::vector<Mesh3> meshes = wanted_meshes(file, scene, z_up, dxf, layers, unit);
  double hmin = std::numeric_limits<double>::infinity(), hmax = -hmin;
  bool any_triangles = false;
  for (const auto& m : meshes) {
    for (const auto& v : m.v) hmin = std::min(hmin, v.z()), hmax = std::max(hmax, v.z());
    if (m.mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) any_triangles = true;
  }
  if (meshes.empty() && !lw.empty()) hmin = hmax = 0.0;
  if ((meshes.empty() && lw.empty()) || !std::isfinite(hmin))
    throw Error(file.string() + (layers.asked.empty() ? ": the floor plan has no geometry"
                                                      : ": the layers chosen hold no lines the import reads"));

  const double height_m = (hmax - hmin) * unit;
  // A model with real height (walls) has a ceiling; a drawing is flat.
  if (height_m > 0.5) l.ceiling_height = height_m;
  const double cut_m = o.cut_height ? *o.cut_height : std::min(1.2, 0.5 * height_m);
  if (any_triangles && height_m > 1e-6) l.cut_height = cut_m;
  LayerSegments by_layer = lw;
  cut_meshes(meshes, dxf, hmin + cut_m / unit, height_m, unit, by_layer, cancel, progress);
  if (by_layer.empty()) throw Error(file.string() + ": the floor plan has no lines or walls to show from above");

  project::PlanTransform t;
  t.scale = unit;
  t.rotation_deg = o.rotation_deg;
  t.origin = o.origin;
  l.transform = t;
  l.units = units;
  l.up = z_up ? "z" : "y";
  for (auto& n : unit_notes) l.notes.push_back(std::move(n));
  for (const auto& n : layers.notes) l.notes.push_back(n);
  for (const auto& [name, segs] : by_layer) {
    project::PlanLayer layer{.name = name, .outlines = chain_segments(segs, 1e-6 * std::max(1.0, 1.0 / unit))};
    for (auto& line : layer.outlines)
      for (auto& p : line) p = t.apply(p);
    l.layers.push_back(std::move(layer));
  }
  if (dxf) {
    for (auto& n : dxf_unread_entities(file)) l.notes.push_back(std::move(n));
    if (bulges > 0)
      l.notes.push_back("DXF: " + std::to_string(bulges) + " arc segment" + (bulges == 1 ? "" : "s") +
                        " of LWPOLYLINEs drawn as straight lines");
  }
}

}  // namespace waymark::imports::detail

namespace waymark::imports {

std::map<std::string, int> dxf_layer_counts(const std::filesystem::path& file) {
  if (!std::ifstream(file)) throw Error(file.string() + ": cannot open the DXF");
  if (detail::dxf_truncated(file))
    throw Error(file.string() + ": the DXF is truncated (it does not end with EOF): copy or export the file again");
  std::map<std::string, int> counts;
  bool entities = false, in_entity = false;
  detail::for_each_dxf_group(file, [&](const std::string& code, const std::string& value) {
    if (code == "0") {
      if (value == "ENDSEC") entities = false;
      // Sub-entities (VERTEX, SEQEND, ATTRIB) belong to their parent.
      in_entity = entities && value != "VERTEX" && value != "SEQEND" && value != "ATTRIB";
      return true;
    }
    if (code == "2" && value == "ENTITIES") entities = true;
    if (in_entity && code == "8") {
      ++counts[value];
      in_entity = false;
    }
    return true;
  });
  return counts;
}

std::map<std::string, std::string> dxf_hidden_layers(const std::filesystem::path& file) {
  std::map<std::string, std::string> hidden;
  bool tables = false, in_layer = false;
  std::string name;
  long flags = 0, colour = 0;
  auto flush = [&] {
    if (in_layer && !name.empty() && ((flags & 1) || colour < 0)) hidden[name] = (flags & 1) ? "frozen" : "off";
    in_layer = false;
    name.clear();
    flags = colour = 0;
  };
  detail::for_each_dxf_group(file, [&](const std::string& code, const std::string& value) {
    if (code == "0") {
      flush();
      if (value == "ENDSEC") tables = false;
      in_layer = tables && value == "LAYER";
      return true;
    }
    if (code == "2" && value == "TABLES") tables = true;
    if (!in_layer) return true;
    if (code == "2") name = value;
    if (code == "70") flags = std::strtol(value.c_str(), nullptr, 10);
    if (code == "62") colour = std::strtol(value.c_str(), nullptr, 10);
    return true;
  });
  flush();
  return hidden;
}

}  // namespace waymark::imports
