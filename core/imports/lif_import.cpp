#include "core/imports/lif_import.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <unordered_map>

#include "core/base/error.hpp"
#include "core/base/format.hpp"
#include "core/base/input_files.hpp"
#include "core/base/json_reader.hpp"
#include "core/imports/lif_graph.hpp"

namespace waymark::imports {
namespace {

using base::JsonReader;
using detail::LifEdge;
using nlohmann::json;
using Vec2 = Eigen::Vector2d;

// The first of several spellings a key has across LIF versions and drafts.
std::optional<std::string> key_of(const JsonReader& r, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (r.has(n)) return std::string(n);
  return std::nullopt;
}

std::string id_text(const JsonReader& v) {
  if (v.value().is_number_integer()) return std::to_string(v.value().get<long long>());
  const std::string s = v.string();
  if (s.empty()) v.fail("an empty id");
  return s;
}

std::string id_of(JsonReader r, const char* key) { return id_text(r.at(key)); }

Vec2 position(JsonReader r) {
  r.expect_object();
  return {r.at("x").coordinate(), r.at("y").coordinate()};
}

std::string list_of(const std::set<std::string>& s) {
  std::string out;
  for (const auto& x : s) out += (out.empty() ? "" : ", ") + x;
  return out;
}

struct Layout {
  JsonReader r;
  std::string id, level, origin;
  std::string group() const { return level.empty() ? "layout " + id : origin + "\x1f" + level; }
};

std::vector<Layout> layouts_of(JsonReader& root) {
  std::vector<Layout> out;
  auto add = [&](JsonReader l, const std::string& origin) {
    l.expect_object();
    Layout x{l, id_of(l, "layoutId"), "", origin};
    if (l.has("layoutLevelId")) x.level = id_of(l, "layoutLevelId");
    out.push_back(std::move(x));
  };
  // LIF 1.0.0 has layouts[] at the top; 2.0 puts them under origins[], each origin its own frame.
  if (root.has("layouts")) {
    JsonReader ls = root.at("layouts");
    for (size_t i = 0; i < ls.size(); ++i) add(ls.at(i), "");
  }
  if (root.has("origins")) {
    JsonReader os = root.at("origins");
    for (size_t i = 0; i < os.size(); ++i) {
      JsonReader origin = os.at(i);
      origin.expect_object();
      const std::string oid = origin.has("originId") ? id_of(origin, "originId") : "#" + std::to_string(i);
      JsonReader ls = origin.at("layouts");
      for (size_t k = 0; k < ls.size(); ++k) add(ls.at(k), oid);
    }
  }
  if (out.empty()) root.fail("no layouts: expected \"layouts\" (LIF 1.0) or \"origins\"[].\"layouts\" (LIF 2.0)");
  std::set<std::string> ids;
  for (auto& l : out)
    if (!ids.insert(l.id).second) l.r.at("layoutId").fail("duplicate layout \"" + l.id + "\"");
  return out;
}

// The layouts to import: the level of --layout, or --level, or the file's only level.
std::vector<const Layout*> choose(const std::vector<Layout>& all, JsonReader& root, const LayoutImportOptions& o) {
  std::string group;
  if (o.layout_id) {
    const auto it = std::find_if(all.begin(), all.end(), [&](const Layout& l) { return l.id == *o.layout_id; });
    if (it == all.end()) {
      std::set<std::string> ids;
      for (const auto& l : all) ids.insert(l.id);
      root.fail("no layout \"" + *o.layout_id + "\"; the file holds " + list_of(ids));
    }
    group = it->group();
  } else if (o.level) {
    std::set<std::string> groups, levels;
    for (const auto& l : all) {
      if (l.level == *o.level) groups.insert(l.group());
      if (!l.level.empty()) levels.insert(l.level);
    }
    if (groups.empty())
      root.fail("no layout of level \"" + *o.level + "\"; the file's levels: " +
                (levels.empty() ? std::string("none (no layoutLevelId)") : list_of(levels)));
    if (groups.size() > 1)
      root.fail("level \"" + *o.level +
                "\" lies in several origins (coordinate frames): choose a layout with --layout");
    group = *groups.begin();
  } else {
    std::map<std::string, std::vector<const Layout*>> groups;
    for (const auto& l : all) groups[l.group()].push_back(&l);
    if (groups.size() > 1) {
      bool levels = false;
      for (const auto& l : all) levels = levels || !l.level.empty();
      std::set<std::string> names;
      for (const auto& [g, ls] : groups) {
        std::string s = ls.front()->level.empty() ? ls.front()->id : ls.front()->level + " (";
        if (!ls.front()->level.empty()) {
          for (size_t i = 0; i < ls.size(); ++i) s += (i ? ", " : "") + ls[i]->id;
          s += ")";
        }
        names.insert(s);
      }
      if (!levels) root.fail("the file holds the layouts " + list_of(names) + ": choose one with --layout");
      root.fail("the file holds the levels " + list_of(names) +
                ": choose one with --level (every layout of a level is imported as one site), or a layout with "
                "--layout");
    }
    group = groups.begin()->first;
  }
  std::vector<const Layout*> chosen;
  for (const auto& l : all)
    if (l.group() == group) chosen.push_back(&l);
  return chosen;
}

// Names no LIF document uses (Waymark read them before issue 46), refused with the draft's spelling rather
// than read as something the file's author did not write.
void refuse_invented_names(JsonReader r) {
  static const std::pair<const char*, const char*> invented[] = {
      {"mobileRobotTypeEdgeProperties", "vehicleTypeEdgeProperties"},
      {"mobileRobotTypeNodeProperties", "vehicleTypeNodeProperties"},
      {"mobileRobotTypeId", "vehicleTypeIds"},
      {"mobileRobotTypes", "vehicleTypeIds"},
      {"maximumSpeed", "maxSpeed"}};
  for (const auto& [old, draft] : invented)
    if (r.has(old))
      r.at(old).fail(std::string("\"") + old + "\" is no LIF name (earlier Waymark versions read it); the LIF 2 draft writes \"" +
                     draft + "\"");
}

// The vehicle types a property applies to: the draft's vehicleTypeIds[] (LIF.md) and vehicleTypeId (its
// schema and examples, LIF 1.0). Empty: it applies to every vehicle.
std::vector<std::string> types_of(JsonReader& q) {
  q.expect_object();
  refuse_invented_names(q);
  std::vector<std::string> out;
  if (q.has("vehicleTypeIds")) {
    JsonReader ts = q.at("vehicleTypeIds");
    for (size_t i = 0; i < ts.size(); ++i) out.push_back(id_text(ts.at(i)));
    if (out.empty()) ts.fail("vehicleTypeIds names no type");
  }
  if (q.has("vehicleTypeId")) {
    std::string t = id_of(q, "vehicleTypeId");
    if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(std::move(t));
  }
  return out;
}

std::optional<std::string> properties_key(const JsonReader& e) {
  refuse_invented_names(e);
  if (e.has("vehicleTypeEdgeProperties")) return std::string("vehicleTypeEdgeProperties");
  return std::nullopt;
}

// The type --vehicle-type means: exact, or the one type it names by its series or its manufacturer (the
// draft suggests ids "manufacturer.seriesName").
std::string resolve_type(const std::string& asked, const std::set<std::string>& types, const JsonReader& where) {
  if (types.count(asked)) return asked;
  std::set<std::string> match;
  for (const auto& t : types) {
    const bool series = t.size() > asked.size() && t.compare(t.size() - asked.size(), asked.size(), asked) == 0 &&
                        t[t.size() - asked.size() - 1] == '.';
    const bool maker = t.size() > asked.size() && t.compare(0, asked.size(), asked) == 0 && t[asked.size()] == '.';
    if (series || maker) match.insert(t);
  }
  if (match.size() == 1) return *match.begin();
  if (match.size() > 1)
    where.fail("--vehicle-type \"" + asked + "\" names several types: " + list_of(match) +
               " (give the whole vehicleTypeId)");
  where.fail("no edge has properties for vehicle type \"" + asked + "\"; the layout names " +
             (types.empty() ? std::string("none") : list_of(types)));
}

// The first of `holder`'s properties under `key` that applies to `vehicle` (one naming no type applies to all).
std::optional<JsonReader> property_for(JsonReader& holder, const std::string& key, const std::string& vehicle) {
  if (!holder.has(key)) return std::nullopt;
  JsonReader props = holder.at(key);
  for (size_t i = 0; i < props.size(); ++i) {
    JsonReader q = props.at(i);
    const auto types = types_of(q);
    if (types.empty() || std::find(types.begin(), types.end(), vehicle) != types.end()) return q;
  }
  return std::nullopt;
}

struct Budget {
  size_t control_points = 0, path_points = 0;
};

std::vector<Vec2> read_trajectory(JsonReader t, double tol, Budget& budget) {
  t.expect_object();
  int p = 1;  // LIF 2.0: "If not defined, the default value is 1"
  if (t.has("degree")) {
    JsonReader deg = t.at("degree");
    p = deg.integer();
    if (p < 1 || p > 10) deg.fail("expected a NURBS degree from 1 to 10");
  }
  JsonReader cs = t.at("controlPoints");
  if (cs.size() > lif_max_control_points)
    cs.fail(base::format("%zu control points: a trajectory may have %zu", cs.size(), lif_max_control_points));
  budget.control_points += cs.size();
  if (budget.control_points > lif_max_total_control_points)
    cs.fail(base::format("more than %zu control points in all the trajectories read: split the layout",
                         lif_max_total_control_points));
  std::vector<Vec2> P;
  std::vector<double> w;
  for (size_t i = 0; i < cs.size(); ++i) {
    JsonReader c = cs.at(i);
    P.push_back(position(c));
    w.push_back(c.has("weight") ? c.at("weight").positive() : 1.0);
  }
  std::vector<double> U;
  JsonReader ks = t.at("knotVector");
  if (ks.size() > P.size() + p + 1)
    ks.fail(base::format("expected %zu knots (control points + degree + 1), got %zu", P.size() + p + 1, ks.size()));
  for (size_t i = 0; i < ks.size(); ++i) {
    U.push_back(ks.at(i).finite_number());
    if (i > 0 && U[i] < U[i - 1]) ks.at(i).fail("knots must not decrease");
  }
  if (P.size() < static_cast<size_t>(p) + 1)
    cs.fail("a degree-" + std::to_string(p) + " NURBS needs at least " + std::to_string(p + 1) + " control points");
  if (U.size() != P.size() + p + 1)
    ks.fail(base::format("expected %zu knots (control points + degree + 1), got %zu", P.size() + p + 1, U.size()));
  if (!(U[U.size() - 1 - p] > U[p])) ks.fail("the knots leave the curve no domain");
  for (const double wi : w)
    if (!std::isfinite(wi * 1e3 * 1e3)) cs.fail("a weight too large to evaluate the curve with");
  auto path = Nurbs(p, std::move(U), P, w).sample(tol);
  for (const auto& q : path)
    if (!q.allFinite()) t.fail("the curve cannot be evaluated (its weights overflow)");
  budget.path_points += path.size();
  if (budget.path_points > lif_max_path_points)
    t.fail(base::format("the trajectories sample to more than %zu points: split the layout", lif_max_path_points));
  return path;
}

std::optional<detail::LifCorridor> read_corridor(JsonReader& prop) {
  if (!prop.has("corridor") || prop.value()["corridor"].is_null()) return std::nullopt;
  JsonReader c = prop.at("corridor");
  c.expect_object();
  detail::LifCorridor k;
  k.left = c.at("maximumLeftWidth").nonnegative();
  k.right = c.at("maximumRightWidth").nonnegative();
  if (const auto ref = key_of(c, {"corridorReferencePoint", "corridorRefPoint"})) {
    const std::string s = c.at(*ref).string();
    if (s == "CONTOUR")
      k.contour = true;
    else if (s != "KINEMATIC_CENTER" && s != "KINEMATICCENTER")
      c.at(*ref).fail("expected KINEMATIC_CENTER or CONTOUR, got \"" + s + "\"");
  }
  if (k.left > 1000.0 || k.right > 1000.0) c.fail("a corridor wider than 1 km");
  return k;
}

// allowedDeviationXY {a, b, theta}: the ellipse, around a node, within which the vehicle counts as passing
// it. Zero semi-axes ask for "as precisely as the vehicle can", which leaves no deviation to plan for.
std::optional<detail::LifDeviation> read_deviation(JsonReader& holder) {
  if (!holder.has("allowedDeviationXY") || holder.value()["allowedDeviationXY"].is_null()) return std::nullopt;
  JsonReader d = holder.at("allowedDeviationXY");
  d.expect_object();
  detail::LifDeviation x;
  x.a = d.at("a").nonnegative();
  x.b = d.at("b").nonnegative();
  x.theta = d.has("theta") ? d.at("theta").finite_number() : 0.0;
  if (x.a > 1000.0 || x.b > 1000.0) d.fail("an allowed deviation over 1 km");
  return x;
}

// A node's allowed deviation for `vehicle`: its vehicleTypeNodeProperty's allowedDeviationXY or
// maximumAllowedDeviation (a circle), else the nodePosition's allowedDeviationXY (as VDA 5050 places it).
std::optional<detail::LifDeviation> node_deviation(JsonReader n, const std::string& vehicle) {
  n.expect_object();
  refuse_invented_names(n);
  if (auto q = property_for(n, "vehicleTypeNodeProperties", vehicle)) {
    if (auto d = read_deviation(*q)) return d;
    if (q->has("maximumAllowedDeviation")) {
      detail::LifDeviation d;
      d.a = d.b = q->at("maximumAllowedDeviation").nonnegative();
      if (d.a > 1000.0) q->at("maximumAllowedDeviation").fail("an allowed deviation over 1 km");
      return d;
    }
  }
  JsonReader at = n.at("nodePosition");
  return read_deviation(at);
}

struct NodeAt {
  Vec2 p;
  std::string layout;
};

// The level's nodes, and the other levels' only to tell a transition from a dangling edge.
struct LevelNodes {
  std::unordered_map<std::string, NodeAt> here;
  std::unordered_map<std::string, const Layout*> elsewhere;
};

LevelNodes index_nodes(const std::vector<Layout>& all, const std::vector<const Layout*>& chosen) {
  LevelNodes out;
  for (const Layout& l : all) {
    const bool here = std::find(chosen.begin(), chosen.end(), &l) != chosen.end();
    JsonReader nodes = JsonReader(l.r).at("nodes");
    for (size_t i = 0; i < nodes.size(); ++i) {
      JsonReader n = nodes.at(i);
      n.expect_object();
      const std::string id = id_of(n, "nodeId");
      if (!here) {
        out.elsewhere.emplace(id, &l);
        continue;
      }
      if (!out.here.emplace(id, NodeAt{position(n.at("nodePosition")), l.id}).second)
        n.at("nodeId").fail("duplicate node \"" + id + "\"");
    }
  }
  return out;
}

// The vehicle type the import follows: the one asked for, or the only one the edges name (several: refused,
// listing them). Returns every type the edges name.
std::set<std::string> choose_vehicle_type(const std::vector<const Layout*>& chosen, const LayoutImportOptions& o,
                                          ImportedLayout& out) {
  size_t n_edges = 0;
  for (const Layout* l : chosen) n_edges += JsonReader(l->r).at("edges").size();
  if (n_edges > lif_max_edges)
    JsonReader(chosen.front()->r)
        .at("edges")
        .fail(base::format("%zu edges: a layout import reads at most %zu", n_edges, lif_max_edges));
  std::set<std::string> types;
  for (const Layout* l : chosen) {
    JsonReader edges = JsonReader(l->r).at("edges");
    for (size_t i = 0; i < edges.size(); ++i) {
      JsonReader e = edges.at(i);
      e.expect_object();
      if (const auto key = properties_key(e)) {
        JsonReader props = e.at(*key);
        for (size_t k = 0; k < props.size(); ++k) {
          JsonReader q = props.at(k);
          for (auto& t : types_of(q)) types.insert(std::move(t));
        }
      }
    }
  }
  JsonReader first_edges = JsonReader(chosen.front()->r).at("edges");
  if (o.vehicle_type) {
    out.vehicle_type = resolve_type(*o.vehicle_type, types, first_edges);
  } else if (types.size() > 1) {
    first_edges.fail("the edges name the vehicle types " + list_of(types) + ": choose one with --vehicle-type");
  } else if (types.size() == 1) {
    out.vehicle_type = *types.begin();
  }
  return types;
}

// The edges the chosen vehicle drives on this level, each with its speed, corridor, allowed deviation and path;
// the notes say how many were for other vehicles and which lead to another level.
struct EdgeReader {
  const LevelNodes& nodes;
  const std::set<std::string>& types;
  const LayoutImportOptions& o;
  ImportedLayout& out;
  std::vector<LifEdge> kept;
  int skipped = 0;
  std::vector<std::string> transitions;
  std::set<std::string> edge_ids;
  Budget budget;

  void read(const std::vector<const Layout*>& chosen) {
    for (const Layout* l : chosen) {
      JsonReader edges = JsonReader(l->r).at("edges");
      for (size_t i = 0; i < edges.size(); ++i) read_edge(edges.at(i), *l);
    }
    if (skipped > 0)
      out.notes.push_back(std::to_string(skipped) + " edge" + (skipped == 1 ? "" : "s") +
                          " for other vehicle types left out");
    if (!transitions.empty()) {
      std::string s = base::format("%zu transition%s to another level left out (", transitions.size(),
                                   transitions.size() == 1 ? "" : "s");
      for (size_t i = 0; i < std::min<size_t>(transitions.size(), 3); ++i) s += (i ? "; " : "") + transitions[i];
      if (transitions.size() > 3) s += base::format("; and %zu more", transitions.size() - 3);
      out.notes.push_back(s + "): the routes end at the lift or ramp; import that level with --level");
    }
  }

  void read_edge(JsonReader e, const Layout& l) {
    LifEdge edge;
    edge.id = id_of(e, "edgeId");
    edge.layout = l.id;
    if (!edge_ids.insert(edge.id).second) e.at("edgeId").fail("duplicate edge \"" + edge.id + "\"");
    edge.from = id_of(e, "startNodeId");
    edge.to = id_of(e, "endNodeId");
    const bool start_here = nodes.here.count(edge.from), end_here = nodes.here.count(edge.to);
    for (const auto& [end, key, here] :
         {std::tuple{edge.from, "startNodeId", start_here}, std::tuple{edge.to, "endNodeId", end_here}})
      if (!here && !nodes.elsewhere.count(end))
        e.at(key).fail("no node \"" + end + "\" in layout \"" + l.id + "\" or any other layout of the file");
    if (!start_here) {
      const Layout* other = nodes.elsewhere.at(edge.from);
      e.at("startNodeId")
          .fail("edge \"" + edge.id + "\" starts at node \"" + edge.from + "\" of layout \"" + other->id +
                "\" (another level): LIF starts an edge in its own layout");
    }
    const auto key = properties_key(e);
    auto prop = property_for(e, key.value_or(""), out.vehicle_type);
    if (key && !types.empty() && !prop) {
      ++skipped;  // this edge is for other vehicles
      return;
    }
    if (!end_here) {
      const Layout* other = nodes.elsewhere.at(edge.to);
      transitions.push_back("edge " + edge.id + " to node " + edge.to + " of layout " + other->id +
                            (other->level.empty() ? std::string() : " (level " + other->level + ")"));
      return;
    }
    const Vec2 a = nodes.here.at(edge.from).p, b = nodes.here.at(edge.to).p;
    if (prop) read_property(*prop, a, b, edge);
    if (edge.path.empty()) edge.path = {a, b};
    if (edge.from == edge.to && !edge.curved)
      e.fail("edge \"" + edge.id + "\" starts and ends at node \"" + edge.from + "\" with no trajectory");
    kept.push_back(std::move(edge));
  }

  // The vehicle type's edge property: maxSpeed, allowedDeviationXY, the corridor and the trajectory.
  void read_property(JsonReader& prop, const Vec2& a, const Vec2& b, LifEdge& edge) {
    if (prop.has("maxSpeed")) edge.max_speed = prop.at("maxSpeed").positive();
    if (!o.ignore_allowed_deviation)
      if (const auto d = read_deviation(prop)) edge.deviation = d;
    edge.corridor = read_corridor(prop);
    if (!prop.has("trajectory") || prop.value()["trajectory"].is_null()) return;
    edge.path = read_trajectory(prop.at("trajectory"), o.chord_tolerance, budget);
    edge.curved = true;
    // The curve runs between the two nodes: its ends are put exactly on them.
    const double da = (edge.path.front() - a).norm(), db = (edge.path.back() - b).norm();
    if (da > 0.01 || db > 0.01)
      out.notes.push_back(
          base::format("edge %s: its trajectory ends %.3f m and %.3f m from its nodes", edge.id.c_str(), da, db));
    edge.path.front() = a;
    edge.path.back() = b;
  }
};

// The nodes' allowed deviations for the chosen vehicle, as zones beside the edges'.
void deviation_zones(const std::vector<const Layout*>& chosen, const LevelNodes& nodes, std::vector<LifEdge>& kept,
                     ImportedLayout& out) {
  std::vector<detail::LifNodeDeviation> devs;
  for (const Layout* l : chosen) {
    JsonReader ns = JsonReader(l->r).at("nodes");
    for (size_t i = 0; i < ns.size(); ++i)
      if (auto d = node_deviation(ns.at(i), out.vehicle_type)) {
        const std::string id = id_of(ns.at(i), "nodeId");
        devs.push_back({id, nodes.here.at(id).p, std::move(*d)});
      }
  }
  detail::deviation_zones(devs, kept, out);
}

// The stations as pick-and-place zones, each at its stationPosition or the centre of its interaction nodes.
void read_stations(const std::vector<const Layout*>& chosen, const LevelNodes& nodes, const LayoutImportOptions& o,
                   ImportedLayout& out) {
  for (const Layout* l : chosen) {
    JsonReader L = l->r;
    if (!L.has("stations")) continue;
    JsonReader ss = L.at("stations");
    for (size_t i = 0; i < ss.size(); ++i) {
      JsonReader s = ss.at(i);
      s.expect_object();
      const std::string id = id_of(s, "stationId");
      Vec2 c;
      if (s.has("stationPosition")) {
        c = position(s.at("stationPosition"));
      } else {
        JsonReader ns = s.at("interactionNodeIds");
        if (ns.size() == 0) ns.fail("a station needs a stationPosition or interaction nodes");
        c.setZero();
        for (size_t k = 0; k < ns.size(); ++k) {
          const std::string n = id_text(ns.at(k));
          if (!nodes.here.count(n)) ns.at(k).fail("no node \"" + n + "\" on this level");
          c += nodes.here.at(n).p;
        }
        c /= static_cast<double>(ns.size());
      }
      model::Region z;
      z.name = s.has("stationName") ? s.at("stationName").string() : id;
      const double h = 0.5 * o.zone_size;
      z.rect = Eigen::Vector4d(c.x() - h, c.y() - h, c.x() + h, c.y() + h);
      z.polygon = {{c.x() - h, c.y() - h}, {c.x() + h, c.y() - h}, {c.x() + h, c.y() + h}, {c.x() - h, c.y() + h}};
      z.d_max = o.zone_d_max;
      out.zones.push_back(std::move(z));
    }
  }
}

}  // namespace

ImportedLayout read_lif(const json& j, const std::string& source, const LayoutImportOptions& o) {
  JsonReader root(j, source, "", nullptr);
  root.expect_object();
  const std::vector<Layout> all = layouts_of(root);
  const std::vector<const Layout*> chosen = choose(all, root, o);

  ImportedLayout out;
  out.where = source + ": " + chosen.front()->r.where();
  for (const Layout* l : chosen) out.layout_id += (out.layout_id.empty() ? "" : " + ") + l->id;
  out.level = chosen.front()->level;
  if (chosen.size() > 1)
    out.notes.push_back(base::format("level %s: %zu layouts imported as one site (%s)", out.level.c_str(),
                                     chosen.size(), out.layout_id.c_str()));

  const LevelNodes nodes = index_nodes(all, chosen);
  const std::set<std::string> types = choose_vehicle_type(chosen, o, out);
  EdgeReader edges{nodes, types, o, out};
  edges.read(chosen);
  if (!o.ignore_allowed_deviation) deviation_zones(chosen, nodes, edges.kept, out);
  detail::build_routes(std::move(edges.kept), o, out);
  read_stations(chosen, nodes, o, out);
  if (out.trajectories.empty())
    JsonReader(chosen.front()->r)
        .fail("layout \"" + out.layout_id + "\" has no edge to drive" +
              (edges.transitions.empty() ? "" : " on this level (only transitions)"));
  return out;
}

ImportedLayout import_lif(const std::filesystem::path& file, const LayoutImportOptions& o) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw Error(file.string() + ": no such layout file");
  const auto size = std::filesystem::file_size(file, ec);
  if (ec || size > (64u << 20)) throw Error(file.string() + ": cannot read, or larger than 64 MiB");
  base::note_input(file);
  std::ifstream in(file, std::ios::binary);
  return read_lif(base::parse_json(in, file.string()), file.string(), o);
}

}  // namespace waymark::imports
