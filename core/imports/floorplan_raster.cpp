// Raster plans: the image read with stb_image and placed by two clicked pixels and their real distance.
// The layer keeps the placement; its outline is the image's frame in world metres, and floorplan_picture
// gives the sinks the pixels themselves.
// Static: the ui may compile its own copy of stb_image; no symbol clashes.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_ONLY_BMP
#define STBI_ONLY_TGA
#define STBI_ONLY_PNM  // ROS maps: PGM
#define STBI_FAILURE_USERMSG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#include <stb_image.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>

#include "core/base/error.hpp"
#include "core/base/input_files.hpp"
#include "core/imports/floorplan_import.hpp"

namespace waymark::imports::detail {

// What stb_image would read wrongly in silence: a FIFO (it would wait for ever), a binary PGM/PPM whose
// header promises more pixels than the file holds (stb fills the rest, shifting nothing into place), and a
// header with no pixels at all. Returns a PNM's maximum sample value (255 for every other image).
int check_image_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw Error(file.string() + ": cannot read this image: no such file");
  if (!std::filesystem::is_regular_file(file, ec))
    throw Error(file.string() + ": not a regular file (a folder, device, pipe or socket); give the image itself");
  std::ifstream in(file, std::ios::binary);
  // stb_image takes the first two bytes as the magic, whatever follows them ("P51 ..." is a PGM to it).
  char m[2] = {0, 0};
  in.read(m, 2);
  const std::string magic(m, 2);
  if (magic != "P5" && magic != "P6") return 255;
  long long v[3] = {0, 0, 0};
  for (auto& x : v) {
    while (in >> std::ws && in.peek() == '#') in.ignore(1 << 20, '\n');  // comments between the fields
    if (!(in >> x)) throw Error(file.string() + ": the PNM header is broken");
  }
  in.get();  // the one whitespace before the pixels
  const long long header = in.tellg();
  // stb parses the numbers into an int, overflowing past 2^31 (found by fuzz_ros_map): refused first.
  if (v[0] <= 0 || v[1] <= 0 || v[2] <= 0 || v[2] > 65535 || v[0] > 1'000'000 || v[1] > 1'000'000)
    throw Error(file.string() + ": the PNM header says " + std::to_string(v[0]) + " x " + std::to_string(v[1]) +
                " px with maximum " + std::to_string(v[2]) + ": not an image");
  // stb_image as Debian ships it reads past its buffer converting 16-bit PNM (found by fuzz_ros_map);
  // maps are 8-bit (map_saver writes maxval 255).
  if (v[2] > 255)
    throw Error(file.string() + ": a 16-bit PNM (maximum " + std::to_string(v[2]) +
                "); save the map or image with 8 bits per sample (maximum 255)");
  const long long need = v[0] * v[1] * (magic == "P6" ? 3 : 1) * (v[2] > 255 ? 2 : 1);
  const auto size = static_cast<long long>(std::filesystem::file_size(file, ec));
  if (!ec && size - header < need)
    throw Error(file.string() + ": the PNM header says " + std::to_string(v[0]) + " x " + std::to_string(v[1]) +
                " px (" + std::to_string(need) + " bytes) but the file holds " + std::to_string(size - header) +
                ": it is truncated; nothing was imported");
  return static_cast<int>(v[2]);
}

GreyImage load_grey(const std::filesystem::path& file, long long max_pixels) {
  GreyImage g;
  int comp = 0;
  base::note_input(file);
  const int maxval = check_image_file(file);
  if (!stbi_info(file.string().c_str(), &g.width, &g.height, &comp))
    throw Error(file.string() + ": cannot read this image: " + stbi_failure_reason());
  if (static_cast<long long>(g.width) * g.height > max_pixels)
    throw Error(file.string() + ": image too large (" + std::to_string(g.width) + " x " + std::to_string(g.height) +
                " px)");
  unsigned char* data = stbi_load(file.string().c_str(), &g.width, &g.height, &comp, 1);
  if (!data) throw Error(file.string() + ": cannot read this image: " + stbi_failure_reason());
  g.pixels.assign(data, data + static_cast<size_t>(g.width) * g.height);
  stbi_image_free(data);
  // stb keeps a PNM's samples as they are; map_server (GraphicsMagick) reads them as a fraction of the
  // header's maximum: a map saved with maximum 100 has its white at 100.
  if (maxval < 255)
    for (auto& v : g.pixels) v = static_cast<unsigned char>(std::min(255, (std::min<int>(v, maxval) * 255 + maxval / 2) / maxval));
  return g;
}

void import_raster(const std::filesystem::path& file, const FloorplanImportOptions& o, project::Floorplan& l) {
  if (!o.pixels || !o.distance_m)
    throw Error(file.string() + ": a raster plan needs two pixels (x1,y1,x2,y2) and their real distance in metres");
  int w = 0, h = 0, comp = 0;
  check_image_file(file);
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
  project::PlanTransform t;
  t.scale = *o.distance_m / px;
  t.rotation_deg = o.rotation_deg;
  t.flip_y = true;
  t.origin = Eigen::Vector2d::Zero();
  t.origin = o.origin - t.apply(p1);
  l.transform = t;
  l.units = "px";
  l.raster = project::RasterPlacement{w, h, p1, p2, *o.distance_m};
  project::Outline frame;
  for (const auto& c : {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0), Eigen::Vector2d(w, h), Eigen::Vector2d(0, h),
                        Eigen::Vector2d(0, 0)})
    frame.push_back(t.apply(c));
  l.layers.push_back({.name = "frame", .outlines = {std::move(frame)}});
}

}  // namespace waymark::imports::detail

namespace waymark::imports {
namespace {

constexpr int max_side = 8192;  // wider plans are shown averaged down (a GL texture limit; still 1 mm on 8 m)

std::shared_ptr<const scene::Pixels> decode(const std::filesystem::path& file) {
  int w = 0, h = 0, comp = 0;
  unsigned char* data = stbi_load(file.string().c_str(), &w, &h, &comp, 4);
  if (!data) return nullptr;
  const int f = std::max(1, (std::max(w, h) + max_side - 1) / max_side);  // an integer box filter
  auto px = std::make_shared<scene::Pixels>();
  px->width = w / f;
  px->height = h / f;
  px->source_width = w;
  px->source_height = h;
  px->rgba.resize(static_cast<size_t>(px->width) * px->height * 4);
  for (int y = 0; y < px->height; ++y)
    for (int x = 0; x < px->width; ++x)
      for (int c = 0; c < 4; ++c) {
        int sum = 0;
        for (int j = 0; j < f; ++j)
          for (int i = 0; i < f; ++i) sum += data[((static_cast<size_t>(y) * f + j) * w + x * f + i) * 4 + c];
        px->rgba[(static_cast<size_t>(y) * px->width + x) * 4 + c] = static_cast<std::uint8_t>(sum / (f * f));
      }
  stbi_image_free(data);
  return px;
}

}  // namespace

std::shared_ptr<const scene::Pixels> decode_pixels(const std::filesystem::path& file) { return decode(file); }

std::string pixels_key(const std::filesystem::path& file) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) return {};
  const auto mtime = std::filesystem::last_write_time(file, ec);
  if (ec) return {};
  return std::filesystem::absolute(file, ec).string() + "|" + std::to_string(size) + "|" +
         std::to_string(mtime.time_since_epoch().count());
}

std::optional<scene::Picture> place_pixels(const project::Floorplan& layer,
                                           std::shared_ptr<const scene::Pixels> pixels) {
  if (layer.kind != project::FloorplanKind::raster || !layer.raster || !pixels) return std::nullopt;
  scene::Picture pic;
  pic.pixels = std::move(pixels);
  const double w = layer.raster->width, h = layer.raster->height;
  pic.corners = {layer.transform.apply({0, 0}), layer.transform.apply({w, 0}), layer.transform.apply({w, h}),
                 layer.transform.apply({0, h})};
  pic.opacity = static_cast<float>(layer.opacity);
  return pic;
}

std::optional<scene::Picture> floorplan_picture(const project::Floorplan& layer,
                                                const std::filesystem::path& project_file) {
  if (layer.kind != project::FloorplanKind::raster || !layer.raster) return std::nullopt;
  return place_pixels(layer, decode_pixels(resolve_from_project(layer.path, project_file)));
}

}  // namespace waymark::imports
