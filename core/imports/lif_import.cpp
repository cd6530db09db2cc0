#include "core/imports/lif_import.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <set>

#include "core/base/error.hpp"
#include "core/base/input_files.hpp"
#include "core/base/json_reader.hpp"

namespace waymark::imports {
namespace {

using base::JsonReader;
using nlohmann::json;
using Vec2 = Eigen::Vector2d;

// The first of several spellings a key has across LIF versions and drafts.
std::optional<std::string> key_of(const JsonReader& r, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (r.has(n)) return std::string(n);
  return std::nullopt;
}

std::string id_of(JsonReader r, const char* key) {
  JsonReader v = r.at(key);
  if (v.value().is_number_integer()) return std::to_string(v.value().get<long long>());
  const std::string s = v.string();
  if (s.empty()) v.fail("an empty id");
  return s;
}

Vec2 position(JsonReader r) {
  r.expect_object();
  return {r.at("x").coordinate(), r.at("y").coordinate()};
}

struct Edge {
  std::string id, from, to;
  std::vector<Vec2> path;           // from the start node to the end node
  std::optional<double> max_speed;  // m/s
  bool curved = false;
};

// De Boor's algorithm on the homogeneous points (w x, w y, w).
Eigen::Vector3d de_boor(int p, const std::vector<double>& U, const std::vector<Eigen::Vector3d>& Pw, double u) {
  const int n = static_cast<int>(Pw.size()) - 1;
  int k = p;
  while (k < n && u >= U[k + 1]) ++k;
  std::vector<Eigen::Vector3d> d(p + 1);
  for (int j = 0; j <= p; ++j) d[j] = Pw[j + k - p];
  for (int r = 1; r <= p; ++r)
    for (int j = p; j >= r; --j) {
      const double den = U[j + 1 + k - r] - U[j + k - p];
      const double a = den > 0.0 ? (u - U[j + k - p]) / den : 0.0;
      d[j] = (1.0 - a) * d[j - 1] + a * d[j];
    }
  return d[p];
}

// The NURBS polyline: each knot span cut in four, then halved where the curve leaves the chord by more
// than the tolerance (a millimetre), so the polyline is the curve to that tolerance.
std::vector<Vec2> sample_nurbs(int p, const std::vector<double>& U, const std::vector<Vec2>& P,
                               const std::vector<double>& w, double tol) {
  auto at = [&](double u) { return nurbs_point(p, U, P, w, u); };
  const double u0 = U[p], u1 = U[U.size() - 1 - p];
  std::vector<double> breaks;
  for (size_t i = p; i + p + 1 < U.size(); ++i)  // the spans [U[p], U[n+1]]
    if (U[i + 1] > U[i])
      for (int q = 0; q < 4; ++q) breaks.push_back(U[i] + (U[i + 1] - U[i]) * q / 4.0);
  breaks.push_back(u1);
  if (breaks.front() != u0) breaks.insert(breaks.begin(), u0);
  std::vector<Vec2> out{at(breaks.front())};
  std::function<void(double, const Vec2&, double, const Vec2&, int)> refine = [&](double a, const Vec2& pa, double b,
                                                                                  const Vec2& pb, int depth) {
    const double m = 0.5 * (a + b);
    const Vec2 pm = at(m);
    const Vec2 ab = pb - pa;
    const double len = ab.norm();
    const double off = len > 0 ? std::abs(ab.x() * (pm - pa).y() - ab.y() * (pm - pa).x()) / len : (pm - pa).norm();
    if (off > tol && depth < 16) {
      refine(a, pa, m, pm, depth + 1);
      refine(m, pm, b, pb, depth + 1);
    } else {
      out.push_back(pb);
    }
  };
  for (size_t i = 1; i < breaks.size(); ++i) refine(breaks[i - 1], at(breaks[i - 1]), breaks[i], at(breaks[i]), 0);
  return out;
}

std::vector<Vec2> read_trajectory(JsonReader t, double tol) {
  t.expect_object();
  JsonReader deg = t.at("degree");
  const int p = deg.integer();
  if (p < 1 || p > 10) deg.fail("expected a NURBS degree from 1 to 10");
  std::vector<double> U;
  JsonReader ks = t.at("knotVector");
  for (size_t i = 0; i < ks.size(); ++i) {
    U.push_back(ks.at(i).finite_number());
    if (i > 0 && U[i] < U[i - 1]) ks.at(i).fail("knots must not decrease");
  }
  std::vector<Vec2> P;
  std::vector<double> w;
  JsonReader cs = t.at("controlPoints");
  for (size_t i = 0; i < cs.size(); ++i) {
    JsonReader c = cs.at(i);
    P.push_back(position(c));
    w.push_back(c.has("weight") ? c.at("weight").positive() : 1.0);
  }
  if (P.size() < static_cast<size_t>(p) + 1)
    cs.fail("a degree-" + std::to_string(p) + " NURBS needs at least " + std::to_string(p + 1) + " control points");
  if (U.size() != P.size() + p + 1)
    ks.fail("expected " + std::to_string(P.size() + p + 1) + " knots (control points + degree + 1), got " +
            std::to_string(U.size()));
  if (!(U[U.size() - 1 - p] > U[p])) ks.fail("the knots leave the curve no domain");
  return sample_nurbs(p, U, P, w, tol);
}

// The edge property that applies: the chosen vehicle type's (or the only type's).
std::optional<JsonReader> edge_property(JsonReader& e, const std::string& vehicle) {
  const auto key = key_of(e, {"vehicleTypeEdgeProperties", "mobileRobotTypeEdgeProperties"});
  if (!key) return std::nullopt;
  JsonReader props = e.at(*key);
  for (size_t i = 0; i < props.size(); ++i) {
    JsonReader q = props.at(i);
    q.expect_object();
    const auto type_key = key_of(q, {"vehicleTypeId", "mobileRobotTypeId"});
    if (!type_key || id_of(q, type_key->c_str()) == vehicle) return q;
  }
  return std::nullopt;
}

std::set<std::string> vehicle_types(JsonReader& edges) {
  std::set<std::string> types;
  for (size_t i = 0; i < edges.size(); ++i) {
    JsonReader e = edges.at(i);
    e.expect_object();
    const auto key = key_of(e, {"vehicleTypeEdgeProperties", "mobileRobotTypeEdgeProperties"});
    if (!key) continue;
    JsonReader props = e.at(*key);
    for (size_t k = 0; k < props.size(); ++k) {
      JsonReader q = props.at(k);
      q.expect_object();
      if (const auto t = key_of(q, {"vehicleTypeId", "mobileRobotTypeId"})) types.insert(id_of(q, t->c_str()));
    }
  }
  return types;
}

std::string list_of(const std::set<std::string>& s) {
  std::string out;
  for (const auto& x : s) out += (out.empty() ? "" : ", ") + x;
  return out;
}

bool same_path_reversed(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if ((a[i] - b[b.size() - 1 - i]).norm() > 1e-3) return false;
  return true;
}

std::vector<model::Waypoint> waypoints_of(const std::vector<const Edge*>& chain) {
  std::vector<model::Waypoint> w;
  for (const Edge* e : chain)
    for (const Vec2& q : e->path)
      if (w.empty() || (q - w.back().p).norm() > 1e-4) w.push_back({q, 0.0});
  return w;
}

}  // namespace

Eigen::Vector2d nurbs_point(int degree, const std::vector<double>& knots, const std::vector<Eigen::Vector2d>& points,
                            const std::vector<double>& weights, double u) {
  std::vector<Eigen::Vector3d> Pw;
  for (size_t i = 0; i < points.size(); ++i)
    Pw.emplace_back(weights[i] * points[i].x(), weights[i] * points[i].y(), weights[i]);
  u = std::clamp(u, knots[degree], knots[knots.size() - 1 - degree]);
  const Eigen::Vector3d h = de_boor(degree, knots, Pw, u);
  return h.head<2>() / h.z();
}

ImportedLayout read_lif(const json& j, const std::string& source, const LayoutImportOptions& o) {
  JsonReader root(j, source, "", nullptr);
  root.expect_object();
  // LIF 1.0.0 has layouts[] at the top; the 2.0 draft puts them under origins[].
  std::vector<JsonReader> layouts;
  if (root.has("layouts")) {
    JsonReader ls = root.at("layouts");
    for (size_t i = 0; i < ls.size(); ++i) layouts.push_back(ls.at(i));
  }
  if (root.has("origins")) {
    JsonReader os = root.at("origins");
    for (size_t i = 0; i < os.size(); ++i) {
      JsonReader origin = os.at(i);
      origin.expect_object();
      JsonReader ls = origin.at("layouts");
      for (size_t k = 0; k < ls.size(); ++k) layouts.push_back(ls.at(k));
    }
  }
  if (layouts.empty()) root.fail("no layouts: expected \"layouts\" (LIF 1.0) or \"origins\"[].\"layouts\" (LIF 2.0)");
  std::set<std::string> ids;
  for (auto& l : layouts) {
    l.expect_object();
    ids.insert(id_of(l, "layoutId"));
  }
  std::optional<size_t> chosen;
  for (size_t i = 0; i < layouts.size(); ++i)
    if (!o.layout_id || id_of(layouts[i], "layoutId") == *o.layout_id) {
      if (chosen && !o.layout_id)
        root.fail("the file holds the layouts " + list_of(ids) + ": choose one with --layout");
      chosen = i;
      if (o.layout_id) break;
    }
  if (!chosen) root.fail("no layout \"" + *o.layout_id + "\"; the file holds " + list_of(ids));
  JsonReader L = layouts[*chosen];

  ImportedLayout out;
  out.where = source + ": " + L.where();
  out.layout_id = id_of(L, "layoutId");
  std::map<std::string, Vec2> node_at;
  JsonReader nodes = L.at("nodes");
  for (size_t i = 0; i < nodes.size(); ++i) {
    JsonReader n = nodes.at(i);
    n.expect_object();
    const std::string id = id_of(n, "nodeId");
    if (!node_at.emplace(id, position(n.at("nodePosition"))).second)
      n.at("nodeId").fail("duplicate node \"" + id + "\"");
  }
  JsonReader edges = L.at("edges");
  const std::set<std::string> types = vehicle_types(edges);
  if (o.vehicle_type) {
    if (!types.count(*o.vehicle_type))
      edges.fail("no edge has properties for vehicle type \"" + *o.vehicle_type + "\"; the layout names " +
                 (types.empty() ? std::string("none") : list_of(types)));
    out.vehicle_type = *o.vehicle_type;
  } else if (types.size() > 1) {
    edges.fail("the edges name the vehicle types " + list_of(types) + ": choose one with --vehicle-type");
  } else if (types.size() == 1) {
    out.vehicle_type = *types.begin();
  }

  std::vector<Edge> all;
  int skipped = 0;
  std::set<std::string> edge_ids;
  for (size_t i = 0; i < edges.size(); ++i) {
    JsonReader e = edges.at(i);
    Edge edge;
    edge.id = id_of(e, "edgeId");
    if (!edge_ids.insert(edge.id).second) e.at("edgeId").fail("duplicate edge \"" + edge.id + "\"");
    for (const char* end : {"startNodeId", "endNodeId"}) {
      const std::string n = id_of(e, end);
      if (!node_at.count(n)) e.at(end).fail("no node \"" + n + "\" in layout \"" + out.layout_id + "\"");
      (std::string(end) == "startNodeId" ? edge.from : edge.to) = n;
    }
    const auto key = key_of(e, {"vehicleTypeEdgeProperties", "mobileRobotTypeEdgeProperties"});
    auto prop = edge_property(e, out.vehicle_type);
    if (key && !types.empty() && !prop) {
      ++skipped;  // this edge is for other vehicles
      continue;
    }
    const Vec2 a = node_at[edge.from], b = node_at[edge.to];
    if (prop) {
      if (const auto s = key_of(*prop, {"maxSpeed", "maximumSpeed"})) edge.max_speed = prop->at(*s).positive();
      if (prop->has("trajectory") && !prop->value()["trajectory"].is_null()) {
        edge.path = read_trajectory(prop->at("trajectory"), o.chord_tolerance);
        edge.curved = true;
        // The curve runs between the two nodes: its ends are put exactly on them.
        if ((edge.path.front() - a).norm() > 0.01 || (edge.path.back() - b).norm() > 0.01) {
          char buf[200];
          std::snprintf(buf, sizeof buf, "edge %s: its trajectory ends %.3f m and %.3f m from its nodes",
                        edge.id.c_str(), (edge.path.front() - a).norm(), (edge.path.back() - b).norm());
          out.notes.push_back(buf);
        }
        edge.path.front() = a;
        edge.path.back() = b;
      }
    }
    if (edge.path.empty()) edge.path = {a, b};
    if (edge.from == edge.to && !edge.curved)
      e.fail("edge \"" + edge.id + "\" starts and ends at node \"" + edge.from + "\" with no trajectory");
    all.push_back(std::move(edge));
  }
  if (skipped > 0)
    out.notes.push_back(std::to_string(skipped) + " edge" + (skipped == 1 ? "" : "s") +
                        " for other vehicle types left out");

  // An edge and its reverse along the same path are one stretch of route: driven both ways, seen the same.
  std::vector<const Edge*> kept;
  int two_way = 0;
  for (const Edge& e : all) {
    const bool twin = std::any_of(kept.begin(), kept.end(), [&](const Edge* k) {
      return k->from == e.to && k->to == e.from && same_path_reversed(k->path, e.path);
    });
    if (twin)
      ++two_way;
    else
      kept.push_back(&e);
  }
  if (two_way > 0)
    out.notes.push_back(std::to_string(two_way) + " two-way edge" + (two_way == 1 ? "" : "s") +
                        " (the same path both ways) taken once");

  // Chains: from every node that is not a plain pass-through (one edge in, one out), follow the edges
  // through pass-through nodes. What is left over is loops.
  std::map<std::string, int> in, outd;
  std::map<std::string, std::vector<const Edge*>> leaving;
  for (const Edge* e : kept) ++outd[e->from], ++in[e->to], leaving[e->from].push_back(e);
  auto pass_through = [&](const std::string& n) { return in[n] == 1 && outd[n] == 1; };
  std::set<const Edge*> used;
  auto emit = [&](std::vector<const Edge*> chain, bool closed) {
    model::TrajectorySpec t;
    const std::string first = chain.front()->from, last = chain.back()->to;
    t.name = out.layout_id + ": " + (closed ? "loop at " + first : first + " -> " + last);
    t.waypoints = waypoints_of(chain);
    t.closed = closed;
    if (closed && t.waypoints.size() > 1 && (t.waypoints.back().p - t.waypoints.front().p).norm() < 1e-4)
      t.waypoints.pop_back();
    for (const Edge* e : chain)
      if (e->max_speed) t.cruise_speed = std::min(t.cruise_speed.value_or(*e->max_speed), *e->max_speed);
    out.trajectories.push_back(std::move(t));
  };
  for (const Edge* start : kept) {
    if (used.count(start) || pass_through(start->from)) continue;
    std::vector<const Edge*> chain{start};
    used.insert(start);
    while (pass_through(chain.back()->to) && !used.count(leaving[chain.back()->to].front())) {
      chain.push_back(leaving[chain.back()->to].front());
      used.insert(chain.back());
    }
    emit(chain, chain.back()->to == chain.front()->from);  // back where it began: a loop through a junction
  }
  for (const Edge* start : kept) {
    if (used.count(start)) continue;
    std::vector<const Edge*> chain{start};
    used.insert(start);
    while (chain.back()->to != start->from && !used.count(leaving[chain.back()->to].front())) {
      chain.push_back(leaving[chain.back()->to].front());
      used.insert(chain.back());
    }
    emit(chain, chain.back()->to == start->from);
  }

  if (L.has("stations")) {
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
          const std::string n = ns.at(k).value().is_number_integer() ? std::to_string(ns.at(k).value().get<long long>())
                                                                     : ns.at(k).string();
          if (!node_at.count(n)) ns.at(k).fail("no node \"" + n + "\"");
          c += node_at[n];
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
  if (out.trajectories.empty()) L.fail("layout \"" + out.layout_id + "\" has no edge to drive");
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

void apply_layout(project::Project& p, ImportedLayout& layout) {
  std::vector<model::TrajectorySpec> routes;
  for (auto& t : layout.trajectories) {
    if (t.waypoints.size() < 2) {
      layout.notes.push_back("route \"" + t.name +
                             "\" has a single point (its nodes coincide), nothing to drive: "
                             "left out");
      continue;
    }
    routes.push_back(t);
  }
  if (routes.empty())
    throw Error((layout.where.empty() ? std::string() : layout.where + ": ") + "layout \"" + layout.layout_id +
                "\": no route with two points or more for the robot to drive (every route's nodes coincide)");
  p.trajectories = std::move(routes);
  for (const auto& z : layout.zones) {
    auto it = std::find_if(p.regions.begin(), p.regions.end(), [&](const auto& r) { return r.name == z.name; });
    if (it != p.regions.end())
      *it = z;
    else
      p.regions.push_back(z);
  }
  Eigen::Vector4d b = p.bounds;
  auto grow = [&](const Vec2& q) {
    b = {std::min(b[0], q.x() - 2.0), std::min(b[1], q.y() - 2.0), std::max(b[2], q.x() + 2.0),
         std::max(b[3], q.y() + 2.0)};
  };
  for (const auto& t : p.trajectories)
    for (const auto& w : t.waypoints) grow(w.p);
  for (const auto& z : layout.zones)
    for (const auto& q : z.polygon) grow(q);
  p.bounds = b;
}

}  // namespace waymark::imports
