#include "ui/document/settings.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/base/atomic_file.hpp"
#include "core/base/json_reader.hpp"
#include "core/project/project_file.hpp"

namespace waymark::document {

std::filesystem::path config_directory() {
  if (const char* d = std::getenv("WAYMARK_CONFIG_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return std::filesystem::path(x) / "waymark";
  if (const char* h = std::getenv("HOME"); h && *h) return std::filesystem::path(h) / ".config" / "waymark";
  return std::filesystem::temp_directory_path() / "waymark";
}

std::filesystem::path default_settings_path() { return config_directory() / "settings.json"; }

Settings load_settings(const std::filesystem::path& path, std::string* warning) {
  Settings s;
  std::ifstream f(path);
  if (!f) return s;
  try {
    const nlohmann::json j = base::parse_json(f, path.string());
    auto get = [&](const char* key, auto& into) {
      if (j.contains(key)) into = j.at(key).get<std::decay_t<decltype(into)>>();
    };
    if (j.contains("window")) {
      s.window_width = std::clamp(j["window"].value("width", s.window_width), 320, 16384);
      s.window_height = std::clamp(j["window"].value("height", s.window_height), 240, 16384);
    }
    get("recent", s.recent);
    get("snap", s.snap);
    get("grid_step", s.grid_step);
    get("ellipse_every", s.ellipse_every);
    get("montecarlo_override", s.montecarlo_episodes);  // not "montecarlo_episodes": its old 1000 meant "default"
    get("ui_scale", s.ui_scale);
    get("show_fov", s.show_fov);
    get("last_directory", s.last_directory);
    if (s.recent.size() > max_recent) s.recent.resize(max_recent);
    if (!(s.grid_step > 0)) s.grid_step = 0.5;
    s.ellipse_every = std::max(1, s.ellipse_every);
    s.montecarlo_episodes = std::clamp(s.montecarlo_episodes, -1LL, 10'000'000LL);
  } catch (const std::exception& e) {
    if (warning) *warning = path.string() + ": ignored (" + e.what() + ")";
    return Settings{};
  }
  return s;
}

void save_settings(const Settings& s, const std::filesystem::path& path) {
  nlohmann::json j;
  j["window"] = {{"width", s.window_width}, {"height", s.window_height}};
  j["recent"] = s.recent;
  j["snap"] = s.snap;
  j["grid_step"] = s.grid_step;
  j["ellipse_every"] = s.ellipse_every;
  j["montecarlo_override"] = s.montecarlo_episodes;
  j["ui_scale"] = s.ui_scale;
  j["show_fov"] = s.show_fov;
  j["last_directory"] = s.last_directory;
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  base::write_file_atomic(path, j.dump(2) + "\n");
}

void add_recent(Settings& s, const std::filesystem::path& file) {
  std::error_code ec;
  auto abs = std::filesystem::absolute(file, ec);
  const std::string name = (ec ? file : abs).lexically_normal().string();
  std::erase(s.recent, name);
  s.recent.insert(s.recent.begin(), name);
  if (s.recent.size() > max_recent) s.recent.resize(max_recent);
}

}  // namespace waymark::document
