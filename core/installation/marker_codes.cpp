#include "core/installation/marker_codes.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <unordered_set>

#include "core/base/error.hpp"
#include "core/base/format.hpp"
#include "core/estimation/analysis.hpp"
#include "core/estimation/point_grid.hpp"

namespace waymark::installation {
namespace {

const std::vector<MarkerFamily>& families() {
  static const std::vector<MarkerFamily> f{
      {"aruco_4x4_50", 50},
      {"aruco_4x4_100", 100},
      {"aruco_4x4_250", 250},
      {"aruco_4x4_1000", 1000},
      {"aruco_5x5_50", 50},
      {"aruco_5x5_100", 100},
      {"aruco_5x5_250", 250},
      {"aruco_5x5_1000", 1000},
      {"aruco_6x6_50", 50},
      {"aruco_6x6_100", 100},
      {"aruco_6x6_250", 250},
      {"aruco_6x6_1000", 1000},
      {"aruco_7x7_50", 50},
      {"aruco_7x7_100", 100},
      {"aruco_7x7_250", 250},
      {"aruco_7x7_1000", 1000},
      {"aruco_original", 1024},
      {"apriltag_16h5", 30},
      {"apriltag_25h9", 35},
      {"apriltag_36h10", 2320},
      {"apriltag_36h11", 587},
      // AprilTag 3 (libapriltag): apriltag_ros reads them, OpenCV 4.6's ArUco module does not.
      {"apriltag_circle21h7", 38},
      {"apriltag_circle49h12", 65535},
      {"apriltag_custom48h12", 42211},
      {"apriltag_standard41h12", 2115},
      {"apriltag_standard52h13", 48714},
  };
  return f;
}

std::string normalise(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (s.rfind("dict_", 0) == 0) {
    s = s.substr(5);
    if (s.rfind("apriltag_", 0) == 0) return s;  // DICT_APRILTAG_36h11
    return "aruco_" + s;                         // DICT_4X4_50
  }
  if (s.rfind("tag", 0) == 0) return "apriltag_" + s.substr(3);  // tag36h11
  return s;
}

// FNV-1a, 64 bit: fixed by definition, so codes do not change with the compiler or the platform.
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

std::vector<std::string> marker_family_names() {
  std::vector<std::string> n;
  for (const auto& f : families()) n.push_back(f.name);
  return n;
}

MarkerFamily marker_family(const std::string& name) {
  const std::string n = normalise(name);
  for (const auto& f : families())
    if (f.name == n) return f;
  std::string known;
  for (const auto& f : families()) known += (known.empty() ? "" : ", ") + f.name;
  throw Error("unknown marker family \"" + name + "\"; known: " + known);
}

// The error for a plan that needs more codes than `fam` has, with the families that have enough.
static Error too_few_codes(const MarkerFamily& fam, const project::Project& p, int needed, const std::string& why) {
  std::string fits;
  for (const auto& f : families())
    if (f.size >= needed) fits += (fits.empty() ? "" : ", ") + f.name;
  return Error("/landmarks: marker family " + fam.name + " has " + std::to_string(fam.size) + " codes; this plan of " +
               std::to_string(p.landmarks.size()) + " markers needs at least " + std::to_string(needed) +
               " for the markers seen together (" + why + ")" +
               (fits.empty() ? std::string("; no known family has that many") : "; families that fit: " + fits));
}

std::vector<std::vector<int>> seen_together(const project::Project& p, const MarkerFamily* fam) {
  const int n = static_cast<int>(p.landmarks.size());
  std::vector<std::set<int>> adj(n);
  if (n > 1) {
    const auto analysis = estimation::analyze(p);
    double margin = 0.0;
    for (const auto& ta : analysis.trajectories)
      for (size_t t = 0; t < ta.apriori.a.size(); ++t) margin = std::max({margin, ta.apriori.a[t], ta.lin.d_max[t]});
    const estimation::PointGrid grid(p.landmark_positions(), p.view().r_max + margin);
    // Line of sight (docs/model.md): a marker behind walls or racks from the whole neighbourhood of a step is
    // not seen there. Hidden is decided on the safe side: blocked by the plain rule from the desired position
    // and from 32 points on each of two circles around it (the ellipse's reach and 0.25 m beyond), so that
    // a code is shared only across real walls, never across a gap a robot might see through.
    const auto occluders = estimation::project_occluders(p);
    const auto heights = p.landmark_dz();
    const double h_s = p.robot.sensor_height;
    auto hidden = [&](const Eigen::Vector2d& x, double r, int i) {
      if (!occluders) return false;
      const Eigen::Vector2d l = p.landmarks[i].position();
      const double l_z = h_s + heights[i];
      if (!occluders->blocks(x, h_s, l, l_z)) return false;
      for (const double radius : {r, r + 0.25})
        for (int k = 0; k < 32; ++k) {
          const double a = 2.0 * M_PI * k / 32.0;
          if (!occluders->blocks(x + radius * Eigen::Vector2d(std::cos(a), std::sin(a)), h_s, l, l_z)) return false;
        }
      return true;
    };
    std::vector<int> near, seen, last;
    for (const auto& ta : analysis.trajectories)
      for (size_t t = 0; t < ta.lin.x.size(); ++t) {
        // Visible from some point of the ellipse: within fov of it, so within fov + its major semi-axis.
        const double ellipse = std::max(ta.apriori.a[t], ta.lin.d_max[t]);
        const double r = p.view().r_max + ellipse;
        const Eigen::Vector2d x = ta.lin.x[t].head<2>();
        grid.near(x, near);
        seen.clear();
        for (int i : near)
          if ((p.landmarks[i].position() - x).norm() <= r && !hidden(x, ellipse, i)) seen.push_back(i);
        if (seen == last) continue;  // consecutive steps mostly see the same markers
        // More markers seen at once than the family has codes: no assignment tells them apart, and the
        // pairs would be quadratic in them (10,000 markers at one spot: 5 GiB).
        if (fam && static_cast<int>(seen.size()) > fam->size)
          throw too_few_codes(*fam, p, static_cast<int>(seen.size()),
                              base::format("%zu markers are seen together near (%.2f, %.2f) on route \"%s\"",
                                           seen.size(), x.x(), x.y(), ta.trajectory.name.c_str()));
        for (size_t a = 0; a < seen.size(); ++a)
          for (size_t b = a + 1; b < seen.size(); ++b) adj[seen[a]].insert(seen[b]), adj[seen[b]].insert(seen[a]);
        last = seen;
      }
  }
  std::vector<std::vector<int>> out(n);
  for (int i = 0; i < n; ++i) out[i].assign(adj[i].begin(), adj[i].end());
  return out;
}

std::string code_rule(const CodeTable& t) {
  if (!t.reused) return "every marker has its own " + t.family + " code";
  return "a code of " + t.family +
         " is used again only by markers that are never seen together from any point of "
         "any route: the code and the plan identify each marker";
}

const char* reader_name(MarkerReader r) {
  return r == MarkerReader::aruco_detect ? "fiducial_slam (aruco_detect)" : "apriltag_ros";
}

bool reads(MarkerReader r, const std::string& family) {
  if (r == MarkerReader::aruco_detect) return opencv_dictionary(family) >= 0;
  static const std::set<std::string> april{"apriltag_16h5",          "apriltag_25h9",         "apriltag_36h11",
                                           "apriltag_circle21h7",    "apriltag_circle49h12",  "apriltag_custom48h12",
                                           "apriltag_standard41h12", "apriltag_standard52h13"};
  return april.count(family) > 0;
}

std::vector<std::string> families_with_unique_codes(int markers, const MarkerReader* reader) {
  // 36h11 is AprilTag's robust default and the one family both localizers read; the small ArUco grids read
  // from farthest away where only OpenCV reads them.
  static const char* const preferred[] = {"apriltag_36h11", "apriltag_standard41h12", "apriltag_standard52h13",
                                          "aruco_4x4_50",   "aruco_4x4_100",          "aruco_4x4_250",
                                          "aruco_4x4_1000", "apriltag_36h10"};
  std::vector<std::string> out;
  for (const char* f : preferred) {
    const bool read = reader ? reads(*reader, f)
                             : std::all_of(std::begin(marker_readers), std::end(marker_readers),
                                           [&](MarkerReader r) { return reads(r, f); });
    if (read && marker_family(f).size >= markers) out.push_back(f);
  }
  return out;
}

std::string default_marker_family(const project::Project& p) {
  if (p.installation && !p.installation->family.empty()) return p.installation->family;
  const int n = static_cast<int>(p.landmarks.size());
  if (const auto all = families_with_unique_codes(n); !all.empty()) return all.front();
  const MarkerReader april = MarkerReader::apriltag_ros;
  const auto fits = families_with_unique_codes(n, &april);
  return fits.empty() ? std::string("apriltag_standard52h13") : fits.front();
}

std::string apriltag_library_name(const std::string& family) {
  const std::string prefix = "apriltag_";
  if (family.rfind(prefix, 0) != 0) return {};
  std::string s = family.substr(prefix.size());
  if (!s.empty() && std::isalpha(static_cast<unsigned char>(s[0])))
    s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return "tag" + s;  // tag36h11, tagStandard41h12
}

int opencv_dictionary(const std::string& family) {
  static const char* const order[] = {
      "aruco_4x4_50",  "aruco_4x4_100",  "aruco_4x4_250", "aruco_4x4_1000", "aruco_5x5_50",   "aruco_5x5_100",
      "aruco_5x5_250", "aruco_5x5_1000", "aruco_6x6_50",  "aruco_6x6_100",  "aruco_6x6_250",  "aruco_6x6_1000",
      "aruco_7x7_50",  "aruco_7x7_100",  "aruco_7x7_250", "aruco_7x7_1000", "aruco_original", "apriltag_16h5",
      "apriltag_25h9", "apriltag_36h10", "apriltag_36h11"};
  for (int k = 0; k < static_cast<int>(std::size(order)); ++k)
    if (family == order[k]) return k;
  return -1;
}

std::vector<std::string> markers_sharing_codes(const CodeTable& t) {
  std::map<int, int> users;
  for (const auto& [id, c] : t.codes) ++users[c];
  std::vector<std::string> out;
  for (const auto& [id, c] : t.codes)
    if (users[c] > 1) out.push_back(id);
  return out;
}

CodeTable assign_marker_codes(const project::Project& p, const std::string& family_name) {
  const MarkerFamily fam = marker_family(family_name);
  CodeTable t;
  t.family = fam.name;
  std::map<std::string, int> previous;
  std::string previous_family;
  if (p.installation) {
    previous_family = p.installation->family;
    previous = p.installation->codes;
  }
  const int n = static_cast<int>(p.landmarks.size());
  t.reused = n > fam.size;
  // Which codes a marker may not take: with unique codes every other marker's, else its neighbours'.
  std::vector<std::vector<int>> together;
  if (t.reused) together = seen_together(p, &fam);
  std::map<std::string, int> index;
  for (int i = 0; i < n; ++i) index[p.landmarks[i].id] = i;
  std::vector<int> code(n, -1);
  std::set<int> taken;                                // unique codes: all codes in use
  std::vector<std::unordered_set<int>> forbidden(n);  // shared codes: those of the markers seen with it
  auto allowed = [&](int i, int c) { return t.reused ? !forbidden[i].count(c) : !taken.count(c); };
  auto give = [&](int i, int c) {
    code[i] = c;
    taken.insert(c);
    if (t.reused)
      for (int j : together[i]) forbidden[j].insert(c);
  };
  // Sorted ids: the same set of new landmarks gets the same codes whatever their order in the file.
  std::vector<int> fresh;
  for (const auto& [id, i] : index) {
    auto it = previous.find(id);
    if (previous_family == fam.name && it != previous.end() && it->second >= 0 && it->second < fam.size &&
        allowed(i, it->second))
      give(i, it->second);
    else
      fresh.push_back(i);
  }
  std::vector<int> uncoded;
  for (int i : fresh) {
    const int start = static_cast<int>(fnv1a(p.landmarks[i].id) % static_cast<std::uint64_t>(fam.size));
    for (int k = 0; k < fam.size && code[i] < 0; ++k)
      if (allowed(i, (start + k) % fam.size)) give(i, (start + k) % fam.size);
    if (code[i] < 0) uncoded.push_back(i);
  }
  if (!uncoded.empty()) {
    // How many codes a plan needs: a greedy colouring, most constrained markers first.
    std::vector<int> order(n), colour(n, -1);
    for (int i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return together[a].size() > together[b].size(); });
    int needed = 0;
    for (int i : order) {
      std::set<int> used;
      for (int j : together[i]) used.insert(colour[j]);
      int c = 0;
      while (used.count(c)) ++c;
      colour[i] = c;
      needed = std::max(needed, c + 1);
    }
    throw too_few_codes(fam, p, needed, p.landmarks[uncoded.front()].id + " has none left");
  }
  for (int i = 0; i < n; ++i) t.codes[p.landmarks[i].id] = code[i];
  t.changed = previous_family != fam.name || previous != t.codes;
  return t;
}

void store_code_table(project::Project& p, const CodeTable& t) {
  p.installation = project::MarkerCodes{t.family, t.codes};
}

}  // namespace waymark::installation
