#pragma once
// The floor plan's file beside the project: where it is stored, and a raster plan's pixels for the sinks.
// The plan itself is project::Floorplan (core/project/floorplan.hpp), parsed with the project.
#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/project/floorplan.hpp"
#include "core/scene/primitives.hpp"

namespace waymark::imports {

// The layer's file as it is stored relative to `project_file`'s folder (absolute when on another root).
std::string relative_to_project(const std::filesystem::path& file, const std::filesystem::path& project_file);
std::filesystem::path resolve_from_project(const std::string& stored, const std::filesystem::path& project_file);

// A raster plan's pixels, decoded at most 8192 px a side (a GL texture limit; averaged down beyond it).
// Null for a file that is gone or cannot be read. Blocks: the editor decodes through its picture cache.
std::shared_ptr<const scene::Pixels> decode_pixels(const std::filesystem::path& file);
// What identifies a decoded file: its path, size and modification time; empty when it is gone.
std::string pixels_key(const std::filesystem::path& file);
// The pixels laid where the plan's transform puts them, for every sink that draws the scene; null for a model
// plan or without pixels (the scene then shows the plan's frame only).
std::optional<scene::Picture> place_pixels(const project::Floorplan& plan, std::shared_ptr<const scene::Pixels> pixels);
// Both, now (the headless sinks).
std::optional<scene::Picture> floorplan_picture(const project::Floorplan& plan,
                                                const std::filesystem::path& project_file);

}  // namespace waymark::imports
