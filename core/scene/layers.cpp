#include "core/scene/layers.hpp"

#include "core/base/error.hpp"

namespace waymark::scene {
namespace {

constexpr std::array<std::string_view, layer_count> names = {
    "floorplan",    "grid",     "regions",   "coverage",  "lanes", "fov",    "ellipses",
    "trajectories", "failures", "landmarks", "formation", "labels", "scale", "legend", "title"};

// The names a --layers list may use: every layer but `labels`, which follows the layers it labels.
bool choosable(int i) { return i != static_cast<int>(LayerId::labels); }

std::string known_names() {
  std::string s;
  for (int i = 0; i < layer_count; ++i)
    if (choosable(i)) s += (s.empty() ? "" : ", ") + std::string(names[i]);
  return s + " (and all, none, default)";
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

}  // namespace

std::string_view layer_name(LayerId id) { return names[static_cast<int>(id)]; }

LayerSet LayerSet::all() {
  LayerSet s;
  for (int i = 0; i < layer_count; ++i) s.set(static_cast<LayerId>(i));
  return s;
}

LayerSet LayerSet::defaults() { return all().set(LayerId::fov, false).set(LayerId::lanes, false); }

LayerSet parse_layers(std::string_view list) {
  LayerSet out = LayerSet::defaults();
  bool replaced = false;  // the first plain name starts from an empty set
  while (!list.empty()) {
    const auto comma = list.find(',');
    std::string_view tok = trim(list.substr(0, comma));
    list = comma == std::string_view::npos ? std::string_view{} : list.substr(comma + 1);
    if (tok.empty()) continue;
    char sign = 0;
    if (tok.front() == '+' || tok.front() == '-') {
      sign = tok.front();
      tok.remove_prefix(1);
    }
    if (tok == "all" || tok == "none" || tok == "default") {
      out = tok == "all" ? LayerSet::all() : tok == "none" ? LayerSet::none() : LayerSet::defaults();
      replaced = true;
      continue;
    }
    int found = -1;
    for (int i = 0; i < layer_count; ++i)
      if (choosable(i) && (names[i] == tok || (tok == "scale_bar" && i == static_cast<int>(LayerId::scale_bar))))
        found = i;
    if (found < 0) throw Error("unknown layer '" + std::string(tok) + "'; known layers: " + known_names());
    if (sign == 0 && !replaced) {
      out = LayerSet::none();
      replaced = true;
    }
    const auto id = static_cast<LayerId>(found);
    out.set(id, sign != '-');
    if (id == LayerId::grid && sign == 0) out.set(LayerId::scale_bar);
  }
  return out;
}

}  // namespace waymark::scene
