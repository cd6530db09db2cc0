#include "core/project/project_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/base/atomic_file.hpp"
#include "core/base/error.hpp"
#include "core/base/input_files.hpp"
#include "core/base/json_reader.hpp"
#include "core/model/angles.hpp"
#include "core/model/hardware_profiles.hpp"

namespace waymark::project {
namespace {

using base::JsonReader;
using nlohmann::json;
constexpr size_t max_waypoints = 100'000;
constexpr size_t max_landmarks = 10'000;
constexpr int max_marker_number = 999'999;
constexpr size_t max_trajectories = 1'000;
constexpr std::uintmax_t max_project_bytes = 32u << 20;

model::Point read_point(const JsonReader& r) {
  if (r.size() != 2) r.fail("expected a point [x, y]");
  return {r.at(0).coordinate(), r.at(1).coordinate()};
}

model::Polygon read_polygon(const JsonReader& r) {
  const size_t n = r.size();
  if (n < 3) r.fail("a polygon needs at least 3 points, has " + std::to_string(n));
  model::Polygon poly;
  for (size_t i = 0; i < n; ++i) poly.push_back(read_point(r.at(i)));
  return poly;
}

Eigen::Vector4d read_rect(const JsonReader& r) {
  if (r.size() != 4) r.fail("expected a rectangle [x0, y0, x1, y1]");
  Eigen::Vector4d v;
  for (int i = 0; i < 4; ++i) v[i] = r.at(i).coordinate();
  if (!(v[2] > v[0] && v[3] > v[1])) r.fail("a rectangle needs x1 > x0 and y1 > y0");
  return v;
}

template <int N>
Eigen::Matrix<double, N, 1> read_vector(JsonReader& parent, const std::string& key,
                                        const Eigen::Matrix<double, N, 1>& fallback) {
  if (!parent.has(key)) return fallback;
  JsonReader r = parent.at(key);
  if (r.size() != N) r.fail("expected " + std::to_string(N) + " numbers");
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = r.at(i).nonnegative();
  return v;
}

model::RobotProfile read_robot(JsonReader r) {
  r.expect_object();
  // A named hardware profile gives the defaults; the file's keys override them.
  const std::string name = r.string("profile", "reference");
  const auto named = model::hardware_profile(name);
  if (!named && name != model::reference_profile().name) {
    std::string known = model::reference_profile().name;
    for (const auto& h : model::hardware_profiles())
      if (h.profile.name != model::reference_profile().name) known += ", " + h.profile.name;
    r.at("profile").fail("unknown profile \"" + name + "\"; known: " + known +
                         " (for a robot of your own, keep \"reference\" and give the values that differ)");
  }
  model::RobotProfile p = named.value_or(model::reference_profile());
  p.name = name;
  p.dt = r.positive("dt", p.dt);
  p.sigma_v = r.nonnegative("sigma_v", p.sigma_v);
  p.sigma_omega = r.nonnegative("sigma_omega", p.sigma_omega);
  p.sigma_r = r.positive("sigma_r", p.sigma_r);
  p.sigma_b = r.positive("sigma_b", p.sigma_b);
  p.fov = r.positive("fov", p.fov);
  p.sigma0 = read_vector<3>(r, "sigma0", p.sigma0);
  p.lqr_c = read_vector<3>(r, "lqr_c", p.lqr_c);
  p.lqr_d = read_vector<2>(r, "lqr_d", p.lqr_d);
  p.cruise_speed = r.positive("cruise_speed", p.cruise_speed);
  p.max_turn_rate = r.positive("max_turn_rate", p.max_turn_rate);
  p.path_tolerance = r.nonnegative("path_tolerance", p.path_tolerance);
  p.radius = r.nonnegative("radius", p.radius);
  // Before routes followed the drawing, a pure-pursuit follower steered this far ahead.
  r.retire("lookahead", "no longer used: routes follow the drawing within robot.path_tolerance");
  p.r_min = r.nonnegative("r_min", p.r_min);
  if (r.has("sensor_height")) p.sensor_height = r.at("sensor_height").coordinate();
  if (r.has("landmark_height")) p.landmark_height = r.at("landmark_height").coordinate();
  p.opening_angle = r.nonnegative("opening_angle", p.opening_angle);
  p.marker_size = r.nonnegative("marker_size", p.marker_size);
  p.sigma_p = r.positive("sigma_p", p.sigma_p);
  p.sigma_psi = r.positive("sigma_psi", p.sigma_psi);
  p.marker_yaw = r.boolean("marker_yaw", p.marker_yaw);
  p.paper_visibility = r.boolean("paper_visibility", p.paper_visibility);
  p.source = r.string("source", p.source);
  if (r.has("p_detect")) {
    auto v = r.at("p_detect");
    p.p_detect = v.number();
    if (!(p.p_detect > 0.0 && p.p_detect <= 1.0)) v.fail("p_detect must be in (0, 1]");
  } else if (r.has("sensor_height")) {
    p.p_detect = 1.0;  // a profile written in full before detections could fail: every one succeeded
  }
  if (r.has("min_visible")) {
    auto v = r.at("min_visible");
    p.min_visible = v.integer();
    if (!(p.min_visible >= 0 && p.min_visible <= 20)) v.fail("min_visible must be in [0, 20]");
  } else if (r.has("sensor_height")) {
    p.min_visible = 0;  // written in full before the requirement existed
  }
  if (r.has("surface_mounted"))
    p.surface_mounted = r.boolean("surface_mounted", p.surface_mounted);
  else if (r.has("sensor_height"))
    p.surface_mounted = false;
  try {
    model::validate(p);
  } catch (const Error& e) {
    r.fail(e.what());
  }
  return p;
}

model::TrajectorySpec read_trajectory(JsonReader r, size_t index) {
  r.expect_object();
  model::TrajectorySpec t;
  t.name = r.string("name", "trajectory " + std::to_string(index + 1));
  t.closed = r.boolean("closed", false);
  if (r.has("cruise_speed")) t.cruise_speed = r.at("cruise_speed").positive();
  JsonReader w = r.at("waypoints");
  const size_t n = w.size();
  // One waypoint loads (a route being drawn, saved or autosaved half way) and is reported when analysed;
  // an empty list is no route at all.
  if (n < 1) w.fail("a trajectory needs at least two waypoints, has 0");
  if (n > max_waypoints) w.fail("more than " + std::to_string(max_waypoints) + " waypoints");
  for (size_t i = 0; i < n; ++i) {
    JsonReader wi = w.at(i);
    wi.expect_object();
    model::Waypoint wp;
    wp.p = {wi.at("x").coordinate(), wi.at("y").coordinate()};
    wp.dwell = wi.within("dwell", 0.0, 0.0, 86400.0, "s");
    if (i > 0 && (wp.p - t.waypoints.back().p).norm() < 1e-6)
      wi.fail("repeats waypoint " + std::to_string(i - 1) + " (zero-length segment)");
    t.waypoints.push_back(wp);
  }
  if (t.closed && n > 1 && (t.waypoints.front().p - t.waypoints.back().p).norm() < 1e-6)
    w.at(n - 1).fail("the last waypoint repeats the first; a closed trajectory closes by itself");
  return t;
}

model::Region read_region(JsonReader r, size_t index) {
  r.expect_object();
  model::Region g;
  g.name = r.string("name", "region " + std::to_string(index + 1));
  g.d_max = r.at("d_max").positive();
  const bool has_rect = r.has("rect"), has_poly = r.has("polygon");
  if (has_rect == has_poly) r.fail("a region needs exactly one of \"rect\" or \"polygon\"");
  if (has_rect) {
    g.rect = read_rect(r.at("rect"));
    g.polygon = model::rectangle((*g.rect)[0], (*g.rect)[1], (*g.rect)[2], (*g.rect)[3]);
  } else {
    g.polygon = read_polygon(r.at("polygon"));
  }
  return g;
}

model::Area read_area(JsonReader r, size_t index, const model::RobotProfile& robot) {
  r.expect_object();
  model::Area a;
  a.name = r.string("name", "area " + std::to_string(index + 1));
  if (a.name.empty()) r.at("name").fail("an area needs a name (its lanes are named after it)");
  a.outline = read_polygon(r.at("outline"));
  if (!(model::polygon_area(a.outline) > 1e-6)) r.at("outline").fail("the outline encloses no area");
  if (r.has("holes")) {
    JsonReader hs = r.at("holes");
    for (size_t i = 0, n = hs.size(); i < n; ++i) {
      a.holes.push_back(read_polygon(hs.at(i)));
      if (!(model::polygon_area(a.holes.back()) > 1e-6)) hs.at(i).fail("the hole encloses no area");
    }
  }
  if (r.has("d_max")) a.d_max = r.at("d_max").positive();
  if (r.has("speed")) {
    JsonReader v = r.at("speed");
    a.speed = v.positive();
    if (*a.speed > 20.0) v.fail("speed must be in (0, 20] m/s");
  }
  if (r.has("lane_spacing")) {
    JsonReader v = r.at("lane_spacing");
    a.lane_spacing = v.positive();
    if (a.lane_spacing < model::min_lane_spacing || a.lane_spacing > model::max_lane_spacing)
      v.fail("lane_spacing must be in [0.1, 20] m");
  }
  if (r.has("headings")) {
    JsonReader v = r.at("headings");
    a.headings = v.integer();
    if (a.headings < 2 || a.headings > model::max_headings || a.headings % 2 != 0)
      v.fail("headings must be an even number from 2 to 72 (every lane direction in both senses)");
  }
  // Bounded work before any lane is made: the lattice is about area / spacing metres per heading, and its turns
  // add about 2 / m of that (m: turn_line_every; 8 turns per crossing, each about the gap between crossings).
  const double steps = model::polygon_area(a.outline) / a.lane_spacing * a.headings *
                       (1.0 + 2.0 / model::turn_line_every(a)) / (a.speed.value_or(robot.cruise_speed) * robot.dt);
  if (steps > model::max_project_steps)
    r.at(r.has("lane_spacing") ? "lane_spacing" : "outline")
        .fail("its lanes would need about " + std::to_string(static_cast<long long>(steps)) + " steps, more than the " +
              std::to_string(static_cast<long long>(model::max_project_steps)) +
              " a project may have: widen lane_spacing, use fewer headings or split the floor");
  return a;
}

Landmark read_landmark(JsonReader r) {
  r.expect_object();
  Landmark l;
  l.id = r.at("id").string();
  if (l.id.empty()) r.at("id").fail("a landmark id must not be empty");
  if (r.has("number")) {
    l.number = r.at("number").integer();
    if (l.number < 1 || l.number > max_marker_number)
      r.at("number").fail("a marker number must be from 1 to " + std::to_string(max_marker_number));
  }
  l.x = r.at("x").coordinate();
  l.y = r.at("y").coordinate();
  if (r.has("height")) l.height = r.at("height").coordinate();
  if (r.has("yaw")) l.yaw = model::wrap_angle(r.at("yaw").finite_number());  // (-pi, pi], as every export prints it
  l.fixed = r.boolean("fixed", false);
  l.label = r.string("label", "");
  return l;
}

std::vector<model::Polygon> read_polygons(JsonReader r) {
  std::vector<model::Polygon> out;
  for (size_t i = 0, n = r.size(); i < n; ++i) out.push_back(read_polygon(r.at(i)));
  return out;
}

json section(JsonReader& r, const std::string& key) {
  if (!r.has(key)) return json::object();
  JsonReader s = r.at(key);
  s.expect_object();
  for (const auto& item : s.value().items()) s.accept(item.key());
  return s.value();
}

json point_json(const model::Point& p) { return json::array({p.x(), p.y()}); }
json polygon_json(const model::Polygon& poly) {
  json a = json::array();
  for (const auto& p : poly) a.push_back(point_json(p));
  return a;
}
template <class V>
json vector_json(const V& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

// The project file's reader, one section after the other in the file's order of checks (a later section may read
// an earlier one: the camera's height needs the robot, the areas the robot's radius, the surfaces the floor plan).
struct ProjectReader {
  const json& j;
  const std::string& source;
  LoadResult& out;
  Project& p;
  JsonReader r;

  ProjectReader(const json& j, const std::string& source, LoadResult& out)
      : j(j), source(source), out(out), p(out.project), r(j, source, "", &out.warnings) {}

  void read() {
    header();
    if (r.has("sheet")) sheet(r.at("sheet"));
    if (r.has("bounds")) p.bounds = read_rect(r.at("bounds"));
    if (r.has("robot")) p.robot = read_robot(r.at("robot"));
    if (r.has("sensor")) sensor(r.at("sensor"));
    if (r.has("p_min")) p_min(r.at("p_min"));
    p.d_max = r.positive("d_max", p.d_max);
    if (r.has("ceiling_height")) {
      const auto h = r.at("ceiling_height");
      if (!(h.coordinate() > 0.0)) h.fail("expected a positive height in metres");
      p.ceiling_height = h.coordinate();
    }
    if (p.sensor == model::SensorType::camera_marker) camera_sees_markers();
    if (r.has("trajectories")) trajectories(r.at("trajectories"));
    if (r.has("regions")) {
      JsonReader rs = r.at("regions");
      for (size_t i = 0, n = rs.size(); i < n; ++i) p.regions.push_back(read_region(rs.at(i), i));
    }
    if (r.has("areas")) areas(r.at("areas"));
    if (r.has("landmarks")) landmarks(r.at("landmarks"));
    if (r.has("mounting")) mounting(r.at("mounting"));
    if (r.has("montecarlo")) {
      r.accept("montecarlo");
      p.montecarlo = project::read_montecarlo_section(j["montecarlo"], source, &out.warnings);
    }
    if (r.has("formation")) {
      r.accept("formation");
      p.formation = formation::parse_formation_section(j["formation"], source, &out.warnings);
    }
    if (r.has("installation")) {
      JsonReader c = r.at("installation");
      p.installation = read_marker_codes(c);
    }
    if (r.has("floorplan")) floorplan(r.at("floorplan"));
    if (p.mounting.surfaces) surfaces_on_the_plan();
    p.placement = section(r, "placement");
    p.extra = r.unread();
  }

  void header() {
    r.expect_object();
    if (r.at("format").string() != "waymark-project") r.at("format").fail("not a waymark project");
    const int version = r.at("version").integer();
    if (version > project_format_version)
      r.at("version").fail("written by a newer Waymark (format version " + std::to_string(version) +
                           "); this build reads version " + std::to_string(project_format_version) +
                           " and will not half-read it");
    if (version < 1) r.at("version").fail("unknown format version " + std::to_string(version));
    p.name = r.string("name", "");
    p.description = r.string("description", "");
  }

  void sheet(JsonReader sh) {
    sh.expect_object();
    p.sheet.author = sh.string("author", "");
    p.sheet.revision = sh.string("revision", "");
    p.sheet.date = sh.string("date", "");
    if (sh.has("north")) p.sheet.north_deg = sh.at("north").finite_number();
  }

  void sensor(JsonReader s) {
    const std::string name = s.string();  // its own error already names the place
    try {
      p.sensor = model::sensor_from_string(name);
    } catch (const Error& e) {
      s.fail(e.what());
    }
  }

  void p_min(JsonReader v) {
    p.p_min = v.probability();
    if (p.p_min > max_p_min)
      v.fail(
          "p_min must be at most 0.99999 (1 - 1e-5): beyond it the ellipses grow for a guarantee no Monte "
          "Carlo run of a practical size can confirm");
  }

  // The camera sees a marker within a circle set by its height: without one it sees nothing.
  void camera_sees_markers() {
    const auto h = p.default_landmark_height();
    const char* key = r.has("ceiling_height") ? "ceiling_height" : r.has("robot") ? "robot" : "sensor";
    if (!h)
      r.at(key).fail(
          "the camera-marker sensor needs the markers' height: set ceiling_height (or "
          "robot.landmark_height)");
    const double radius = model::camera_visible_radius(p.robot, *h - p.robot.sensor_height);
    if (!(radius > 0.0))
      r.at(key).fail("a marker " + std::to_string(*h - p.robot.sensor_height) +
                     " m above the camera is never wholly in view (visible radius " + std::to_string(radius) +
                     " m): raise the ceiling height, widen the opening angle or use smaller markers");
  }

  void trajectories(JsonReader ts) {
    const size_t n = ts.size();
    if (n > max_trajectories) ts.fail("more than " + std::to_string(max_trajectories) + " trajectories");
    // Bounded work before anything is generated: per trajectory, then over the project.
    for (size_t i = 0; i < n; ++i) {
      p.trajectories.push_back(read_trajectory(ts.at(i), i));
      try {
        model::check_step_bound(p.trajectories.back(), p.robot);
      } catch (const Error& e) {
        ts.at(i).fail(e.what());
      }
    }
    try {
      model::check_project_steps(p.trajectories, p.robot);
    } catch (const Error& e) {
      ts.fail(e.what());
    }
  }

  void areas(JsonReader as) {
    std::set<std::string> names;
    for (size_t i = 0, n = as.size(); i < n; ++i) {
      p.areas.push_back(read_area(as.at(i), i, p.robot));
      if (!names.insert(p.areas.back().name).second)
        as.at(i).at("name").fail("another area is called \"" + p.areas.back().name + "\"");
    }
  }

  void landmarks(JsonReader ls) {
    const size_t n = ls.size();
    if (n > max_landmarks) ls.fail("more than " + std::to_string(max_landmarks) + " landmarks");
    std::set<std::string> ids;
    std::map<int, std::string> numbers;
    for (size_t i = 0; i < n; ++i) {
      const Landmark& l = p.landmarks.emplace_back(read_landmark(ls.at(i)));
      if (!ids.insert(l.id).second) ls.at(i).fail("duplicate landmark id \"" + l.id + "\"");
      if (l.number > 0 && !numbers.emplace(l.number, l.id).second)
        ls.at(i).at("number").fail("marker number " + std::to_string(l.number) + " is also " + numbers[l.number] +
                                   "'s");
    }
  }

  void mounting(JsonReader m) {
    m.expect_object();
    if (m.has("allowed")) p.mounting.allowed = read_polygons(m.at("allowed"));
    if (m.has("forbidden")) p.mounting.forbidden = read_polygons(m.at("forbidden"));
    p.mounting.min_spacing = m.nonnegative("min_spacing", 0.0);
    if (m.has("surfaces")) {
      JsonReader list = m.at("surfaces");
      auto& names = p.mounting.surfaces.emplace();
      for (size_t i = 0; i < list.size(); ++i) names.push_back(list.at(i).string());
    }
    if (m.has("surface_spacing")) {
      JsonReader v = m.at("surface_spacing");
      p.mounting.surface_spacing = v.positive();
      if (!(p.mounting.surface_spacing >= 0.01 && p.mounting.surface_spacing <= 100.0))
        v.fail("surface_spacing must be in [0.01, 100] m");
    }
  }

  void floorplan(JsonReader f) {
    f.expect_object();
    // A version-1 section that held only the code table is no floor plan.
    const bool codes_only = f.value().size() == 1 && f.has("installation");
    Floorplan plan = read_floorplan(f, &p.installation);
    const bool said =
        std::any_of(plan.layers.begin(), plan.layers.end(), [](const PlanLayer& l) { return l.sight_given; });
    if (!codes_only && !plan.layers.empty() && !said)
      out.warnings.push_back(source +
                             ": /floorplan: its layers block no sight line (a project from before line of "
                             "sight); give them heights with 'waymark import-floorplan ... --layer-height "
                             "LAYER=H|full' or in the editor's inspector (Floor plan)");
    if (!codes_only) p.floorplan = std::move(plan);
  }

  void surfaces_on_the_plan() {
    const auto names = p.floorplan ? p.floorplan->layer_names() : std::vector<std::string>{};
    for (size_t i = 0; i < p.mounting.surfaces->size(); ++i)
      if (std::find(names.begin(), names.end(), (*p.mounting.surfaces)[i]) == names.end())
        out.warnings.push_back(source + ": /mounting/surfaces/" + std::to_string(i) +
                               ": the floor plan has no layer \"" + (*p.mounting.surfaces)[i] +
                               "\"; it carries no landmark");
  }
};

}  // namespace

LoadResult from_json(const json& j, const std::string& source) {
  LoadResult out;
  ProjectReader(j, source, out).read();
  return out;
}

LoadResult parse_project(const std::string& text, const std::string& source) {
  return from_json(base::parse_json(text, source), source);
}

LoadResult load_project(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw Error(path.string() + ": no such file");
  if (std::filesystem::is_directory(status)) throw Error(path.string() + ": is a folder, not a project file");
  if (!std::filesystem::is_regular_file(status))
    throw Error(path.string() + ": not a regular file (a device, pipe or socket); give a project file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw Error(path.string() + ": cannot read: " + ec.message());
  // A distribution centre of 5 km of routes is 0.3 MB; 32 MiB parses in a few seconds and under 0.5 GB.
  if (size > max_project_bytes)
    throw Error(path.string() + ": " + std::to_string(size >> 20) +
                " MiB, larger than the 32 MiB a project may be; refused");
  base::note_input(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_project(ss.str(), path.string());
}

namespace {

// The project file's writer, one function a section.
json sheet_json(const SheetInfo& s) {
  json sh = json::object();
  if (!s.author.empty()) sh["author"] = s.author;
  if (!s.revision.empty()) sh["revision"] = s.revision;
  if (!s.date.empty()) sh["date"] = s.date;
  if (s.north_deg != 0.0) sh["north"] = s.north_deg;
  return sh;
}

json robot_json(const model::RobotProfile& r) {
  json jr = {{"profile", r.name},
             {"dt", r.dt},
             {"sigma_v", r.sigma_v},
             {"sigma_omega", r.sigma_omega},
             {"sigma_r", r.sigma_r},
             {"sigma_b", r.sigma_b},
             {"fov", r.fov},
             {"sigma0", vector_json(r.sigma0)},
             {"lqr_c", vector_json(r.lqr_c)},
             {"lqr_d", vector_json(r.lqr_d)},
             {"cruise_speed", r.cruise_speed},
             {"max_turn_rate", r.max_turn_rate},
             {"path_tolerance", r.path_tolerance}};
  if (r.radius != model::RobotProfile{}.radius) jr["radius"] = r.radius;
  const model::RobotProfile ref = model::reference_profile();
  const bool hardware =
      r.r_min != ref.r_min || r.sensor_height != ref.sensor_height || r.landmark_height != ref.landmark_height ||
      r.opening_angle != ref.opening_angle || r.marker_size != ref.marker_size || r.sigma_p != ref.sigma_p ||
      r.sigma_psi != ref.sigma_psi || r.marker_yaw != ref.marker_yaw || r.paper_visibility != ref.paper_visibility ||
      r.p_detect != ref.p_detect || r.min_visible != ref.min_visible || r.surface_mounted != ref.surface_mounted ||
      r.source != ref.source || (r.name != ref.name && model::hardware_profile(r.name).has_value());
  if (!hardware) return jr;
  // Written in full, so that a named profile's later defaults never change this file's meaning.
  jr["r_min"] = r.r_min;
  jr["sensor_height"] = r.sensor_height;
  if (r.landmark_height) jr["landmark_height"] = *r.landmark_height;
  jr["opening_angle"] = r.opening_angle;
  jr["marker_size"] = r.marker_size;
  jr["sigma_p"] = r.sigma_p;
  jr["sigma_psi"] = r.sigma_psi;
  jr["marker_yaw"] = r.marker_yaw;
  jr["paper_visibility"] = r.paper_visibility;
  jr["p_detect"] = r.p_detect;
  jr["min_visible"] = r.min_visible;
  jr["surface_mounted"] = r.surface_mounted;
  if (!r.source.empty()) jr["source"] = r.source;
  return jr;
}

json trajectories_json(const std::vector<model::TrajectorySpec>& trajectories) {
  json out = json::array();
  for (const auto& t : trajectories) {
    json jt = {{"name", t.name}, {"closed", t.closed}};
    if (t.cruise_speed) jt["cruise_speed"] = *t.cruise_speed;
    json w = json::array();
    for (const auto& wp : t.waypoints) {
      json jw = {{"x", wp.p.x()}, {"y", wp.p.y()}};
      if (wp.dwell > 0.0) jw["dwell"] = wp.dwell;
      w.push_back(jw);
    }
    jt["waypoints"] = w;
    out.push_back(jt);
  }
  return out;
}

json regions_json(const std::vector<model::Region>& regions) {
  json out = json::array();
  for (const auto& g : regions) {
    json jg = {{"name", g.name}, {"d_max", g.d_max}};
    if (g.rect)
      jg["rect"] = vector_json(*g.rect);
    else
      jg["polygon"] = polygon_json(g.polygon);
    out.push_back(jg);
  }
  return out;
}

json areas_json(const std::vector<model::Area>& areas) {
  json out = json::array();
  for (const auto& a : areas) {
    json ja = {{"name", a.name}, {"outline", polygon_json(a.outline)}};
    if (!a.holes.empty()) {
      ja["holes"] = json::array();
      for (const auto& h : a.holes) ja["holes"].push_back(polygon_json(h));
    }
    if (a.d_max) ja["d_max"] = *a.d_max;
    if (a.speed) ja["speed"] = *a.speed;
    ja["lane_spacing"] = a.lane_spacing;
    ja["headings"] = a.headings;
    out.push_back(ja);
  }
  return out;
}

json landmarks_json(const std::vector<Landmark>& landmarks) {
  json out = json::array();
  for (const auto& l : landmarks) {
    json jl = {{"id", l.id}};
    if (l.number > 0) jl["number"] = l.number;
    jl["x"] = l.x;
    jl["y"] = l.y;
    if (l.height) jl["height"] = *l.height;
    if (l.yaw) jl["yaw"] = *l.yaw;
    if (l.fixed) jl["fixed"] = true;
    if (!l.label.empty()) jl["label"] = l.label;
    out.push_back(jl);
  }
  return out;
}

json mounting_json(const MountingConstraints& mounting) {
  json m = {{"min_spacing", mounting.min_spacing}};
  m["allowed"] = json::array();
  for (const auto& poly : mounting.allowed) m["allowed"].push_back(polygon_json(poly));
  m["forbidden"] = json::array();
  for (const auto& poly : mounting.forbidden) m["forbidden"].push_back(polygon_json(poly));
  if (mounting.surfaces) m["surfaces"] = *mounting.surfaces;
  if (mounting.surface_spacing != MountingConstraints{}.surface_spacing) m["surface_spacing"] = mounting.surface_spacing;
  return m;
}

}  // namespace

json to_json(const Project& p) {
  json j = p.extra;
  j["format"] = "waymark-project";
  j["version"] = project_format_version;
  j["name"] = p.name;
  if (!p.description.empty()) j["description"] = p.description;
  if (p.sheet != SheetInfo{}) j["sheet"] = sheet_json(p.sheet);
  j["bounds"] = vector_json(p.bounds);
  j["robot"] = robot_json(p.robot);
  j["sensor"] = std::string(model::to_string(p.sensor));
  j["p_min"] = p.p_min;
  j["d_max"] = p.d_max;
  if (p.ceiling_height) j["ceiling_height"] = *p.ceiling_height;
  j["trajectories"] = trajectories_json(p.trajectories);
  j["regions"] = regions_json(p.regions);
  if (!p.areas.empty()) j["areas"] = areas_json(p.areas);
  j["landmarks"] = landmarks_json(p.landmarks);
  j["mounting"] = mounting_json(p.mounting);
  if (p.montecarlo) j["montecarlo"] = project::montecarlo_section_json(*p.montecarlo);
  if (p.formation) j["formation"] = formation::formation_section_json(*p.formation);
  if (p.floorplan) j["floorplan"] = floorplan_json(*p.floorplan);
  if (p.installation) j["installation"] = marker_codes_json(*p.installation);
  if (!p.placement.empty()) j["placement"] = p.placement;
  return j;
}

std::string serialize_project(const Project& p) { return to_json(p).dump(2) + "\n"; }

void check_loads_again(const std::string& text, const std::filesystem::path& path) {
  if (text.size() > max_project_bytes)
    throw Error(path.string() + ": not written: the project would be " + std::to_string(text.size() >> 20) +
                " MiB, over the 32 MiB the loader reads (a floor plan of that many outlines: import it with fewer "
                "layers, a coarser map or a larger resolution)");
  try {
    parse_project(text, path.string());
  } catch (const Error& e) {
    std::string why = e.what();
    if (why.rfind(path.string() + ": ", 0) == 0) why.erase(0, path.string().size() + 2);
    throw Error(path.string() + ": not written, as the loader would refuse it: " + why);
  }
}

void save_project(const Project& p, const std::filesystem::path& path) {
  const std::string text = serialize_project(p);
  check_loads_again(text, path);
  base::write_file_atomic(path, text);
}

}  // namespace waymark::project
