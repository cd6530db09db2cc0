#pragma once
// Decoded raster plans for a front end that must never wait: the first look at a file starts its decode
// as a task and returns null; a later look finds the pixels. Owned by whoever draws (the canvas, the
// import dialog's preview), bounded to a few files (the least recently used go), and emptied with its
// owner, whose destructor cancels and joins a decode still running.
#include <cstddef>
#include <filesystem>
#include <list>
#include <memory>
#include <optional>
#include <string>

#include "core/session/tasks.hpp"
#include "core/project/floorplan.hpp"
#include "core/scene/primitives.hpp"

namespace waymark::session {

class PictureCache {
 public:
  explicit PictureCache(std::size_t capacity = 4) : capacity_(capacity) {}

  // The file's pixels, or null while they decode and for a file that cannot be read. With `wait` the call
  // blocks until they are decoded (a screenshot run, never the UI loop).
  std::shared_ptr<const scene::Pixels> pixels(const std::filesystem::path& file, bool wait = false);
  // The plan's picture placed in the world (null for model plans and while decoding).
  std::optional<scene::Picture> floorplan_picture(const project::Floorplan& plan,
                                                  const std::filesystem::path& project_file, bool wait = false);
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::string key;
    Task<std::shared_ptr<const scene::Pixels>> decoding;
    std::shared_ptr<const scene::Pixels> pixels;
    bool decoded = false;
  };
  std::size_t capacity_;
  std::list<Entry> entries_;  // most recently used first
  TaskRunner runner_;         // last: destroyed first, joining any decode before the entries go
};

}  // namespace waymark::session
