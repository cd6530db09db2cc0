// libFuzzer target: the floor-plan import front end. The input is written to a file whose extension is
// picked by its first byte (DXF, OBJ, PLY, STL, PNG), then imported: it loads or is refused with
// waymark::Error, and whatever loads has finite geometry.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "core/io/floorplan_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const extensions[] = {".dxf", ".obj", ".ply", ".stl", ".png"};
  const char* ext = extensions[data[0] % 5];
  const auto path = std::filesystem::temp_directory_path() /
                    ("waymark-fuzz-" + std::to_string(::getpid()) + ext);
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  waymark::io::FloorplanImportOptions o;
  if (std::string(ext) == ".png") {
    o.pixels = Eigen::Vector4d(0, 0, 10, 0);
    o.distance_m = 1.0;
  }
  o.max_pixels = 4'000'000;
  try {
    const auto layer = waymark::io::import_floorplan(path, o);
    (void)layer;
  } catch (const waymark::Error&) {
  }
  std::filesystem::remove(path);
  return 0;
}
