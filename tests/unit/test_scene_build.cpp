// Building the scene from a project and its results: what each layer holds (no GL).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include <optional>

#include "core/base/error.hpp"
#include "core/estimation/analysis.hpp"
#include "core/exports/config_export.hpp"
#include "core/model/geometry.hpp"
#include "core/project/project_file.hpp"
#include "core/scene/build.hpp"
#include "core/scene/build_detail.hpp"
#include "core/scene/geometry.hpp"

#include "support/examples.hpp"
#include "support/t4_fixture.hpp"

using namespace waymark;
using namespace waymark::scene;

namespace {

using test_support::t4_with_landmarks;

template <class T>
std::vector<T> items_of(const Scene& s, LayerId id) {
  std::vector<T> out;
  if (const Layer* l = s.find(id))
    for (const auto& it : l->items)
      if (const T* x = std::get_if<T>(&it)) out.push_back(*x);
  return out;
}

bool any_text(const Scene& s, const std::string& needle) {
  for (const auto& l : s.layers)
    for (const auto& it : l.items)
      if (const auto* t = std::get_if<Text>(&it); t && t->text.find(needle) != std::string::npos) return true;
  return false;
}

// The distance from q to the polyline through pts.
double distance_to_line(const Point& q, const std::vector<Point>& pts) {
  double best = (q - pts.front()).norm();
  for (size_t i = 1; i < pts.size(); ++i) best = std::min(best, model::distance_to_segment(q, pts[i - 1], pts[i]));
  return best;
}

}  // namespace

TEST(SimplifyPolyline, KeepsEveryPointWithinTheTolerance) {
  std::vector<Point> straight;
  for (int i = 0; i <= 1000; ++i) straight.emplace_back(0.01 * i, 2.0 - 0.005 * i);
  const auto two = simplify_polyline(straight, 1e-6);
  ASSERT_EQ(two.size(), 2u) << "a straight run is its two ends";
  EXPECT_EQ(two.front(), straight.front());
  EXPECT_EQ(two.back(), straight.back());
  // A closed loop (first point = last) of radius 5, sampled every 0.36 deg, at 1 mm: the chord's sagitta
  // r (1 - cos(theta / 2)) <= 1 mm gives theta <= 2 acos(1 - 0.0002), 2.29 deg, so at least 157 points.
  std::vector<Point> loop;
  for (int i = 0; i <= 1000; ++i)
    loop.emplace_back(5.0 * std::cos(2.0 * M_PI * i / 1000.0), 5.0 * std::sin(2.0 * M_PI * i / 1000.0));
  const auto kept = simplify_polyline(loop, 1e-3);
  EXPECT_GE(kept.size(), 157u);
  EXPECT_LT(kept.size(), 400u);
  EXPECT_EQ(kept.front(), loop.front());
  EXPECT_EQ(kept.back(), loop.back());
  for (const auto& q : loop) EXPECT_LE(distance_to_line(q, kept), 1e-3 + 1e-12);
  EXPECT_EQ(simplify_polyline({{1.0, 1.0}, {2.0, 2.0}}, 1.0).size(), 2u);
}

// The drawn path lies within a quarter pixel of every point of the desired one.
TEST(SceneBuild, DrawnPathsKeepEveryPointWithinAQuarterPixel) {
  const auto p = t4_with_landmarks();
  const auto in = input_from_project(p, nullptr);
  const View v = default_view(in, LayerSet::defaults(), {}, 1920, 1080);
  LayerSet only = LayerSet::none();
  only.set(LayerId::trajectories);
  const auto lines = items_of<Polyline>(build_scene(in, v, only), LayerId::trajectories);
  ASSERT_EQ(lines.size(), p.trajectories.size());
  const auto paths = detail::desired_paths(in);
  size_t samples = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    EXPECT_LT(lines[i].points.size(), paths[i].size() / 4) << "straight stretches are drawn as their ends";
    for (const auto& x : paths[i]) EXPECT_LE(distance_to_line({x[0], x[1]}, lines[i].points) * v.px_per_m, 0.25 + 1e-9);
    samples += paths[i].size();
  }
  EXPECT_GT(samples, 100u);
}

TEST(SceneBuild, LayersInDrawingOrderAsChosen) {
  const auto p = t4_with_landmarks();
  const auto a = estimation::analyze(p);
  const auto in = input_from_project(p, &a);
  const auto layers = LayerSet::defaults();
  const auto s = build_scene(in, default_view(in, layers, {}, 1200, 800), layers);
  std::vector<LayerId> ids;
  for (const auto& l : s.layers) ids.push_back(l.id);
  EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end(), [](LayerId x, LayerId y) {
    // title and legend come last, in either order
    auto rank = [](LayerId i) { return i == LayerId::title || i == LayerId::legend ? 100 : static_cast<int>(i); };
    return rank(x) < rank(y);
  }));
  EXPECT_EQ(s.find(LayerId::fov), nullptr);
  const auto only = build_scene(in, default_view(in, layers, {}, 1200, 800), parse_layers("landmarks"));
  ASSERT_EQ(only.layers.size(), 1u);
}

TEST(SceneBuild, LandmarksAsTrianglesWithIds) {
  const auto p = t4_with_landmarks();
  const auto in = input_from_project(p, nullptr);
  const auto s = build_scene(in, View::fit(p.bounds, 800, 800), parse_layers("landmarks"));
  const auto markers = items_of<Marker>(s, LayerId::landmarks);
  ASSERT_EQ(markers.size(), p.landmarks.size());
  for (size_t i = 0; i < markers.size(); ++i) {
    EXPECT_EQ(markers[i].shape, MarkerShape::triangle);
    EXPECT_EQ(markers[i].position, p.landmarks[i].position());
  }
  EXPECT_TRUE(any_text(s, "L7"));
}

// Issue 21: a marker shows its number where it has one (the plans' identity); a dwell is drawn with its time.
TEST(SceneBuild, MarkerNumbersAndDwells) {
  auto p = t4_with_landmarks();
  p.landmarks[0].number = 42;
  p.trajectories[0].waypoints[1].dwell = 1.5;
  const auto in = input_from_project(p, nullptr);
  const auto s = build_scene(in, View::fit(p.bounds, 800, 800), parse_layers("landmarks,trajectories"));
  EXPECT_TRUE(any_text(s, "42"));
  EXPECT_FALSE(any_text(s, p.landmarks[0].id + " ")) << "its id is not printed beside it";
  EXPECT_TRUE(any_text(s, "dwell 1.5 s"));
  bool square = false;
  for (const auto& m : items_of<Marker>(s, LayerId::trajectories))
    square |= m.shape == MarkerShape::square && m.position == p.trajectories[0].waypoints[1].p;
  EXPECT_TRUE(square);
}

TEST(SceneBuild, EllipsesEveryKthStepColouredByRatio) {
  const auto p = t4_with_landmarks();
  const auto a = estimation::analyze(p);
  const auto in = input_from_project(p, &a);
  const int T = a.trajectories[0].trajectory.T();
  BuildOptions all;
  all.ellipse_every = 1;
  all.ellipse_min_spacing_px = 0.0;
  const auto s1 = build_scene(in, View::fit(p.bounds, 800, 800), parse_layers("ellipses"), all);
  const auto e1 = items_of<Ellipse>(s1, LayerId::ellipses);
  ASSERT_EQ(static_cast<int>(e1.size()), T + 1);
  // The ellipse's major semi-axis is a_t itself (000 eq. 16) and its colour is a_t / d_max's.
  const auto& ta = a.trajectories[0];
  for (int t : {0, T / 3, T}) {
    EXPECT_NEAR(e1[t].semi_major, ta.apriori.a[t], 1e-9 * (1 + ta.apriori.a[t]));
    EXPECT_EQ(with_alpha(e1[t].outline.color, 255), ratio_color(ta.apriori.a[t] / ta.lin.d_max[t]));
  }
  BuildOptions every10;
  every10.ellipse_every = 10;
  const auto s10 = build_scene(in, View::fit(p.bounds, 800, 800), parse_layers("ellipses"), every10);
  EXPECT_EQ(static_cast<int>(items_of<Ellipse>(s10, LayerId::ellipses).size()), T / 10 + 1 + (T % 10 != 0));
  // Level of detail: zoomed out to 100 px for the hall, ellipses at least 6 px apart whatever was asked.
  BuildOptions lod = all;
  lod.ellipse_min_spacing_px = 6.0;
  const View small = View::fit(p.bounds, 100, 100);
  const auto e = items_of<Ellipse>(build_scene(in, small, parse_layers("ellipses"), lod), LayerId::ellipses);
  const double step_px = ta.trajectory.length / T * small.px_per_m;
  const int k = static_cast<int>(std::ceil(6.0 / step_px));
  ASSERT_GT(k, 1);
  EXPECT_EQ(static_cast<int>(e.size()), T / k + 1 + (T % k != 0));
}

TEST(SceneBuild, FailuresMarkedWhereTheGuaranteeFails) {
  auto p = t4_with_landmarks();
  p.landmarks.resize(3);  // too few: the guarantee fails after the first stretch
  const auto a = estimation::analyze(p);
  ASSERT_FALSE(a.guarantee_holds());
  const auto in = input_from_project(p, &a);
  const auto s = build_scene(in, View::fit(p.bounds, 800, 800), parse_layers("failures,title"));
  const auto bands = items_of<Polyline>(s, LayerId::failures);
  ASSERT_FALSE(bands.empty());
  const int f = a.trajectories[0].first_failure();
  EXPECT_TRUE(bands.front().points.front().isApprox(a.trajectories[0].trajectory.x[f].head<2>()));
  EXPECT_EQ(items_of<Marker>(s, LayerId::failures).front().shape, MarkerShape::cross);
  EXPECT_TRUE(any_text(s, "fails at t " + std::to_string(f)));
  EXPECT_TRUE(any_text(s, "FAILS"));
}

TEST(SceneBuild, TitleBlockShowsTheGuaranteeAndPmcWhenKnown) {
  auto p = t4_with_landmarks();
  const auto a = estimation::analyze(p);
  auto in = input_from_project(p, &a);
  auto s = build_scene(in, View::fit(p.bounds, 1600, 900), parse_layers("title"));
  EXPECT_TRUE(any_text(s, p.name));
  EXPECT_TRUE(any_text(s, "p_min 0.99"));
  EXPECT_TRUE(any_text(s, "d_max 0.50 m"));
  EXPECT_TRUE(any_text(s, std::to_string(p.landmarks.size()) + " landmarks"));
  EXPECT_TRUE(any_text(s, "p_MC not run"));
  p.montecarlo = project::read_montecarlo_section(
      {{"result",
        {{"p_mc", 0.99312}, {"interval", {0.991, 0.995}}, {"episodes", 500}, {"p_run", 0.95}, {"verdict", "meets"}}}},
      "test", nullptr);
  in = input_from_project(p, &a);
  s = build_scene(in, View::fit(p.bounds, 1600, 900), parse_layers("title"));
  EXPECT_TRUE(any_text(s, "Monte Carlo meets p_min, 500 episodes"));
  EXPECT_TRUE(any_text(s, "p_MC 0.9931 [0.9910, 0.9950], p_run 0.950"));
}

TEST(SceneBuild, PanelBesideTheDrawingWhenThereIsRoom) {
  const auto p = t4_with_landmarks();
  const auto a = estimation::analyze(p);
  const auto in = input_from_project(p, &a);
  const auto layers = LayerSet::defaults();
  const View v = default_view(in, layers, {}, 1920, 1080);
  const auto s = build_scene(in, v, layers);
  const Layer* title = s.find(LayerId::title);
  ASSERT_NE(title, nullptr);
  const auto box = std::get<Polygon>(title->items.front());
  EXPECT_EQ(box.space, Space::screen);
  // The panel's left edge lies right of the hall's right edge: it covers no path.
  EXPECT_GT(box.points[0].x(), v.to_pixel({p.bounds[2], 0}).x());
  EXPECT_LE(box.points[1].x(), 1920.0);
}

TEST(SceneBuild, FormationRobotsEdgesAndEllipses) {
  const auto p = t4_with_landmarks();
  auto in = input_from_project(p, nullptr);
  FormationInput f;
  f.robots = {{"1", {5, 5}, true, Eigen::Matrix2d::Identity() * 0.01},
              {"2", {5.8, 5}, false, Eigen::Matrix2d::Identity() * 0.02},
              {"3", {5.4, 5.7}, false, Eigen::Matrix2d::Zero()}};
  f.edges = {{0, 1}, {1, 2}, {2, 0}, {0, 7}};  // the last is out of range: ignored
  in.formation = f;
  const auto s = build_scene(in, View::fit(p.bounds, 800, 800), parse_layers("formation"));
  EXPECT_EQ(items_of<Polyline>(s, LayerId::formation).size(), 3u);
  EXPECT_EQ(items_of<Ellipse>(s, LayerId::formation).size(), 2u);
  // Three robots, a ring for the one with an absolute sensor, and the heading arrow.
  EXPECT_EQ(items_of<Marker>(s, LayerId::formation).size(), 5u);
  EXPECT_GE(content_bounds(in)[2], 5.8);
}

// T5's deposit zone has landmark L2 just above it: its label moves below the zone rather than cover L2;
// no path name covers a landmark either.
TEST(SceneBuild, RegionLabelsKeepClearOfLandmarks) {
  const auto p =
      project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/t5-pick-place-range-bearing.json").project;
  ASSERT_EQ(p.regions.size(), 2u);
  const auto in = input_from_project(p, nullptr);
  const auto layers = LayerSet::defaults();
  for (auto [w, h] : {std::pair{1400, 900}, {1920, 1080}, {800, 600}}) {
    const View v = default_view(in, layers, {}, w, h);
    const auto s = build_scene(in, v, layers);
    std::vector<Eigen::Vector4d> labels;
    for (const auto& l : s.layers)
      if (l.id == LayerId::labels)  // the zones' and the path's names, placed
        for (const auto& it : l.items)
          if (const auto* t = std::get_if<Text>(&it)) labels.push_back(estimated_text_box(*t, v));
    ASSERT_EQ(labels.size(), 5u) << "two zones, the path's name and its two dwells";
    for (const auto& lm : p.landmarks) {
      const Eigen::Vector2d q = v.to_pixel(lm.position());
      const Eigen::Vector4d symbol(q.x() - 8, q.y() - 8, q.x() + 8, q.y() + 8);
      for (const auto& b : labels) EXPECT_FALSE(boxes_overlap(b, symbol)) << lm.id << " at " << w << "x" << h;
    }
  }
}

// Issue 47 point 4: zone and route names are drawn after every route line and marker, so that none crosses
// them ("dock 7, d_max 0.20 m" under an aisle's line); the labels layer is not chosen by name.
TEST(SceneBuild, NamesAreDrawnOverRoutesAndMarkers) {
  const auto p =
      project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/t5-pick-place-range-bearing.json").project;
  const auto in = input_from_project(p, nullptr);
  const auto layers = LayerSet::defaults();
  const auto s = build_scene(in, default_view(in, layers, {}, 1400, 900), layers);
  std::optional<size_t> routes, markers, labels;
  int names = 0;
  for (size_t i = 0; i < s.layers.size(); ++i) {
    const auto& l = s.layers[i];
    if (l.id == LayerId::trajectories) routes = i;
    if (l.id == LayerId::landmarks) markers = i;
    if (l.id == LayerId::labels) labels = i;
    for (const auto& it : l.items)
      if (const auto* t = std::get_if<Text>(&it);
          t && t->space == Space::world && (t->text.find("d_max") != std::string::npos ||
                                                        t->text.find(p.trajectories[0].name) != std::string::npos)) {
        ++names;
        EXPECT_EQ(l.id, LayerId::labels) << t->text;
      }
  }
  ASSERT_TRUE(routes && markers && labels);
  EXPECT_GT(*labels, *routes);
  EXPECT_GT(*labels, *markers);
  EXPECT_GE(names, 3) << "two zones and the path";
  EXPECT_THROW(parse_layers("labels"), Error);
}

// T1's path starts beside landmark L4: its name goes to a free corner around the start.
TEST(SceneBuild, PathNameKeepsClearOfLandmarks) {
  const auto p =
      project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/t1-figure-eight-range-bearing.json").project;
  const auto in = input_from_project(p, nullptr);
  const auto layers = LayerSet::defaults();
  const View v = default_view(in, layers, {}, 1920, 1080);
  const auto s = build_scene(in, v, layers);
  int names = 0;
  for (const auto& l : s.layers)
    if (l.id == LayerId::labels)
      for (const auto& it : l.items)
        if (const auto* t = std::get_if<Text>(&it)) {
          ++names;
          for (const auto& lm : p.landmarks) {
            const Eigen::Vector2d q = v.to_pixel(lm.position());
            EXPECT_FALSE(boxes_overlap(estimated_text_box(*t, v), {q.x() - 8, q.y() - 8, q.x() + 8, q.y() + 8}))
                << lm.id;
          }
        }
  EXPECT_EQ(names, 1);
}

TEST(SceneBuild, FloorPlanAndRegionsFromTheProject) {
  auto p = project::load_project(test_support::examples_dir + "t5-pick-place-range-bearing.json").project;
  project::Floorplan plan;
  plan.layers = {{.name = "WALLS", .outlines = {{{0, 0}, {20, 0}, {20, 16}}}},
                 {.name = "RACKS", .outlines = {{{1, 1}, {2, 2}}}}};
  p.floorplan = plan;
  const auto in = input_from_project(p, nullptr);
  ASSERT_EQ(in.floorplan.size(), 2u);  // every layer's outlines
  EXPECT_EQ(in.floorplan[1].size(), 2u);
  EXPECT_DOUBLE_EQ(content_bounds(in)[2], 20.0);
  const auto s = build_scene(in, View::fit(content_bounds(in), 800, 800), parse_layers("floorplan,regions"));
  EXPECT_EQ(items_of<Polyline>(s, LayerId::floorplan).size(), 2u);
  const auto regions = items_of<Polygon>(s, LayerId::regions);
  ASSERT_EQ(regions.size(), p.regions.size());
  EXPECT_EQ(regions[0].triangles.size(), p.regions[0].polygon.size() - 2);
  EXPECT_TRUE(any_text(s, "d_max 0.20 m"));
}

TEST(SceneBuild, EveryExampleBuildsWithAllLayers) {
  for (const auto& entry : std::filesystem::directory_iterator(test_support::examples_dir)) {
    if (entry.path().extension() != ".json") continue;
    const auto p = project::load_project(entry.path()).project;
    const auto a = estimation::analyze(p);
    const auto in = input_from_project(p, &a);
    const auto s = build_scene(in, default_view(in, LayerSet::all(), {}, 1280, 720), LayerSet::all());
    EXPECT_GT(s.item_count(), 10u) << entry.path();
  }
}

TEST(ConfigExport, CarriesLandmarksTmaxAndASummary) {
  auto p = t4_with_landmarks();
  p.montecarlo = project::read_montecarlo_section({{"p_mc", 0.995}, {"episodes", 100}}, "test", nullptr);
  const auto a = estimation::analyze(p);
  const auto j = exports::config_export_json(p, a, p.recorded_montecarlo());
  EXPECT_EQ(j["waymark_config"], 1);
  EXPECT_EQ(j["landmarks"].size(), p.landmarks.size());
  EXPECT_EQ(j["landmarks"][0]["id"], "L1");
  ASSERT_EQ(j["trajectories"].size(), 1u);
  const auto& t = j["trajectories"][0];
  EXPECT_EQ(t["t_max"], a.trajectories[0].apriori.t_max);
  EXPECT_EQ(t["T"], a.trajectories[0].trajectory.T());
  EXPECT_NEAR(t["a"]["max_m"].get<double>(),
              *std::max_element(a.trajectories[0].apriori.a.begin(), a.trajectories[0].apriori.a.end()), 1e-12);
  EXPECT_EQ(j["guarantee_holds"], a.guarantee_holds());
  EXPECT_DOUBLE_EQ(j["montecarlo"]["p_mc"].get<double>(), 0.995);
  p.montecarlo.reset();
  EXPECT_TRUE(exports::config_export_json(p, a, p.recorded_montecarlo())["montecarlo"].is_null());
}

// Issue 47 point 4: a zone's name next to the canvas edge stays whole inside the view ("perimeter" was cut to
// "rimeter"), wherever the zone's own placements would put it.
TEST(SceneBuild, AZoneNameAtTheViewsEdgeStaysInside) {
  auto p = t4_with_landmarks();
  model::Region r;
  r.name = "perimeter";
  r.d_max = 0.2;
  // A thin zone along the hall's left edge, its name wider than the room beside it.
  r.polygon = {{p.bounds[0], p.bounds[1]}, {p.bounds[0] + 0.3, p.bounds[1]}, {p.bounds[0] + 0.3, p.bounds[3]},
               {p.bounds[0], p.bounds[3]}};
  p.regions = {r};
  const View v = View::fit(Eigen::Vector4d(p.bounds[0] - 0.1, p.bounds[1] - 0.1, p.bounds[2], p.bounds[3] + 0.1), 600, 400);
  const auto s = build_scene(input_from_project(p, nullptr), v, parse_layers("regions"));
  int found = 0;
  for (const auto& t : items_of<Text>(s, LayerId::labels)) {
    if (t.text.find("perimeter") == std::string::npos) continue;
    ++found;
    const auto b = estimated_text_box(t, v);
    EXPECT_GE(b[0], 0.0);
    EXPECT_GE(b[1], 0.0);
    EXPECT_LE(b[2], v.width);
    EXPECT_LE(b[3], v.height);
  }
  EXPECT_EQ(found, 1);
}

// Issue 47 point 4: on the distribution centre at the editor's fit, the route "perimeter" was mirrored by the
// label placer past the canvas's left edge ("rimeter"), and markers at the edge read "26" for 1266. Every
// label drawn lies wholly inside the view.
TEST(SceneBuild, NoLabelIsMirroredOutOfTheView) {
  const auto p = project::load_project(test_support::source_dir / "projects" / "distribution-centre-240x160.json").project;
  for (const auto& [w, h] : {std::pair{850, 570}, std::pair{1200, 700}}) {
    const View v = View::fit(p.bounds, w, h);
    const auto s = build_scene(input_from_project(p, nullptr), v, LayerSet::defaults());
    int inside = 0;
    for (const auto& layer : s.layers)
      for (const auto& it : layer.items) {
        const auto* t = std::get_if<Text>(&it);
        if (!t || t->text.empty() || t->space != Space::world) continue;
        const Point q = v.to_pixel(t->position);
        if (q.x() < 0 || q.y() < 0 || q.x() > v.width || q.y() > v.height) continue;
        const auto b = estimated_text_box(*t, v);
        if (b[0] >= 0 && b[1] >= 0 && b[2] <= v.width && b[3] <= v.height) {
          ++inside;
          continue;
        }
        ADD_FAILURE() << "\"" << t->text << "\" runs out of the " << w << " x " << h << " view";
      }
    EXPECT_GT(inside, 100);
  }
}
