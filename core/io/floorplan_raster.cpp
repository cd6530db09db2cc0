// Raster plans: the image read with stb_image and placed by two clicked pixels and their real distance.
// The layer keeps the placement; its outline is the image's frame in world metres (what the scene draws).
// Static: the ui may compile its own copy of stb_image; no symbol clashes.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_ONLY_BMP
#define STBI_ONLY_TGA
#define STBI_FAILURE_USERMSG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#include <stb_image.h>
#pragma GCC diagnostic pop

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/io/floorplan_import.hpp"

namespace waymark::io::detail {

void import_raster(const std::filesystem::path& file, const FloorplanImportOptions& o, FloorplanLayer& l) {
  if (!o.pixels || !o.distance_m)
    throw Error(file.string() + ": a raster plan needs two pixels (x1,y1,x2,y2) and their real distance in metres");
  int w = 0, h = 0, comp = 0;
  // stbi_info reads the header only: the size limit is checked before the pixels are decoded.
  if (!stbi_info(file.string().c_str(), &w, &h, &comp))
    throw Error(file.string() + ": cannot read this image: " + stbi_failure_reason());
  if (static_cast<long long>(w) * h > o.max_pixels)
    throw Error(file.string() + ": image too large (" + std::to_string(w) + " x " + std::to_string(h) + " px)");
  // Decoding proves the file is whole (a truncated PNG has a valid header).
  unsigned char* data = stbi_load(file.string().c_str(), &w, &h, &comp, 1);
  if (!data) throw Error(file.string() + ": cannot read this image: " + stbi_failure_reason());
  stbi_image_free(data);

  const Eigen::Vector2d p1 = o.pixels->head<2>(), p2 = o.pixels->tail<2>();
  const double px = (p2 - p1).norm();
  if (!(px > 0.5)) throw Error(file.string() + ": the two pixels must be apart");
  if (!(*o.distance_m > 0) || !std::isfinite(*o.distance_m)) throw Error("floor plan: the distance must be positive");
  for (const auto& p : {p1, p2})
    if (p.x() < 0 || p.y() < 0 || p.x() > w || p.y() > h)
      throw Error(file.string() + ": a clicked pixel lies outside the " + std::to_string(w) + " x " +
                  std::to_string(h) + " image");

  // Pixel p -> world: p1 lands on the origin, image y points down, then the user's rotation.
  PlanTransform t;
  t.scale = *o.distance_m / px;
  t.rotation_deg = o.rotation_deg;
  t.flip_y = true;
  t.origin = Eigen::Vector2d::Zero();
  t.origin = o.origin - t.apply(p1);
  l.transform = t;
  l.units = "px";
  l.raster = RasterPlacement{w, h, p1, p2, *o.distance_m};
  std::vector<Eigen::Vector2d> frame;
  for (const auto& c : {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0), Eigen::Vector2d(w, h), Eigen::Vector2d(0, h),
                        Eigen::Vector2d(0, 0)})
    frame.push_back(t.apply(c));
  l.outlines.push_back(std::move(frame));
}

}  // namespace waymark::io::detail
