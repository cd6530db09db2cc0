#include "core/session/picture_cache.hpp"

#include <chrono>
#include <thread>

#include "core/imports/floorplan_files.hpp"

namespace waymark::session {

std::shared_ptr<const scene::Pixels> PictureCache::pixels(const std::filesystem::path& file, bool wait) {
  const std::string key = imports::pixels_key(file);
  if (key.empty()) return nullptr;
  auto it = entries_.begin();
  while (it != entries_.end() && it->key != key) ++it;
  if (it == entries_.end()) {
    Entry e;
    e.key = key;
    e.decoding = runner_.run<std::shared_ptr<const scene::Pixels>>(
        "decoding " + file.filename().string(),
        [file](const base::CancelToken&, const base::ProgressFn&) { return imports::decode_pixels(file); });
    entries_.push_front(std::move(e));
    while (entries_.size() > capacity_) entries_.pop_back();  // a decode still running is cancelled, then joined
    it = entries_.begin();
  } else if (it != entries_.begin()) {
    entries_.splice(entries_.begin(), entries_, it);
    it = entries_.begin();
  }
  if (!it->decoded) {
    while (wait && !it->decoding.done()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    if (!it->decoding.done()) return nullptr;
    try {
      it->pixels = it->decoding.take();
    } catch (const std::exception&) {
      it->pixels = nullptr;  // unreadable: the scene shows the plan's frame only
    }
    it->decoded = true;
  }
  return it->pixels;
}

std::optional<scene::Picture> PictureCache::floorplan_picture(const project::Floorplan& plan,
                                                              const std::filesystem::path& project_file, bool wait) {
  if (plan.kind != project::FloorplanKind::raster || !plan.raster) return std::nullopt;
  return imports::place_pixels(plan, pixels(imports::resolve_from_project(plan.path, project_file), wait));
}

}  // namespace waymark::session
