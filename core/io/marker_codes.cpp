#include "core/io/marker_codes.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include "core/error.hpp"

namespace waymark::io {
namespace {

const std::vector<MarkerFamily>& families() {
  static const std::vector<MarkerFamily> f{
      {"aruco_4x4_50", 50},       {"aruco_4x4_100", 100},   {"aruco_4x4_250", 250},   {"aruco_4x4_1000", 1000},
      {"aruco_5x5_50", 50},       {"aruco_5x5_100", 100},   {"aruco_5x5_250", 250},   {"aruco_5x5_1000", 1000},
      {"aruco_6x6_50", 50},       {"aruco_6x6_100", 100},   {"aruco_6x6_250", 250},   {"aruco_6x6_1000", 1000},
      {"aruco_7x7_50", 50},       {"aruco_7x7_100", 100},   {"aruco_7x7_250", 250},   {"aruco_7x7_1000", 1000},
      {"aruco_original", 1024},   {"apriltag_16h5", 30},    {"apriltag_25h9", 35},    {"apriltag_36h10", 2320},
      {"apriltag_36h11", 587},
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

CodeTable assign_marker_codes(const project::Project& p, const std::string& family_name) {
  const MarkerFamily fam = marker_family(family_name);
  if (static_cast<int>(p.landmarks.size()) > fam.size)
    throw Error("marker family " + fam.name + " has " + std::to_string(fam.size) + " codes, the plan needs " +
                std::to_string(p.landmarks.size()));
  CodeTable t;
  t.family = fam.name;
  std::map<std::string, int> previous;
  std::string previous_family;
  if (const auto* inst = p.floorplan.is_object() && p.floorplan.contains("installation") ? &p.floorplan["installation"]
                                                                                           : nullptr;
      inst && inst->is_object()) {
    previous_family = inst->value("family", "");
    if (inst->contains("codes") && (*inst)["codes"].is_object())
      for (const auto& [id, code] : (*inst)["codes"].items())
        if (code.is_number_integer()) previous[id] = code.get<int>();
  }
  std::set<int> taken;
  std::vector<std::string> fresh;
  std::set<std::string> ids;
  for (const auto& l : p.landmarks) ids.insert(l.id);
  // Sorted ids: the same set of new landmarks gets the same codes whatever their order in the file.
  for (const auto& id : ids) {
    auto it = previous.find(id);
    if (previous_family == fam.name && it != previous.end() && it->second >= 0 && it->second < fam.size &&
        !taken.count(it->second)) {
      t.codes[id] = it->second;
      taken.insert(it->second);
    } else {
      fresh.push_back(id);
    }
  }
  for (const auto& id : fresh) {
    int c = static_cast<int>(fnv1a(id) % static_cast<std::uint64_t>(fam.size));
    while (taken.count(c)) c = (c + 1) % fam.size;
    t.codes[id] = c;
    taken.insert(c);
  }
  t.changed = previous_family != fam.name || previous != t.codes;
  return t;
}

nlohmann::json code_table_json(const CodeTable& t) {
  nlohmann::json codes = nlohmann::json::object();
  for (const auto& [id, c] : t.codes) codes[id] = c;
  return {{"family", t.family}, {"codes", codes}};
}

void store_code_table(project::Project& p, const CodeTable& t) {
  if (!p.floorplan.is_object()) p.floorplan = nlohmann::json::object();
  p.floorplan["installation"] = code_table_json(t);
}

}  // namespace waymark::io
