#pragma once
// The editor's settings file (~/.config/waymark/settings.json): window size, recent files, preferences.
// Plain data; a missing or broken file gives the defaults (settings must never stop the editor starting).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace waymark::document {

struct Settings {
  int window_width = 1600, window_height = 1000;
  std::vector<std::string> recent;  // newest first
  bool snap = false;
  double grid_step = 0.5;  // m, the snapping grid
  int ellipse_every = 10;  // the canvas draws the ellipse of every k-th step
  // Monte Carlo episodes of the live check: -1 the project's choice (else auto, until decided), 0 off,
  // N always N (the editor's --episodes).
  long long montecarlo_episodes = -1;
  float ui_scale = 0.0f;  // 0: from the monitor's content scale
  bool show_fov = false;
  std::string last_directory;
};

inline constexpr size_t max_recent = 10;

// $WAYMARK_CONFIG_DIR, else $XDG_CONFIG_HOME/waymark, else $HOME/.config/waymark.
std::filesystem::path config_directory();
std::filesystem::path default_settings_path();

Settings load_settings(const std::filesystem::path& path, std::string* warning = nullptr);
void save_settings(const Settings& s, const std::filesystem::path& path);  // atomic; throws waymark::Error
void add_recent(Settings& s, const std::filesystem::path& file);

}  // namespace waymark::document
