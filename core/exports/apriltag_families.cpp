#include "core/exports/apriltag_families.hpp"

#include <cstdlib>
#include <vector>

#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h10.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagCircle21h7.h>
#include <apriltag/tagCircle49h12.h>
#include <apriltag/tagCustom48h12.h>
#include <apriltag/tagStandard41h12.h>
#include <apriltag/tagStandard52h13.h>

namespace waymark::exports {

AprilTagFamily apriltag_family(const std::string& family) {
  struct Known {
    const char* name;
    apriltag_family_t* (*create)();
    void (*destroy)(apriltag_family_t*);
  };
  static const Known known[] = {
      {"apriltag_16h5", tag16h5_create, tag16h5_destroy},
      {"apriltag_25h9", tag25h9_create, tag25h9_destroy},
      {"apriltag_36h10", tag36h10_create, tag36h10_destroy},
      {"apriltag_36h11", tag36h11_create, tag36h11_destroy},
      {"apriltag_circle21h7", tagCircle21h7_create, tagCircle21h7_destroy},
      {"apriltag_circle49h12", tagCircle49h12_create, tagCircle49h12_destroy},
      {"apriltag_custom48h12", tagCustom48h12_create, tagCustom48h12_destroy},
      {"apriltag_standard41h12", tagStandard41h12_create, tagStandard41h12_destroy},
      {"apriltag_standard52h13", tagStandard52h13_create, tagStandard52h13_destroy},
  };
  for (const auto& k : known)
    if (family == k.name) return AprilTagFamily(k.create(), k.destroy);
  return AprilTagFamily(nullptr, [](apriltag_family_t*) {});
}

std::optional<TagFamily> apriltag_tag_family(const std::string& family) {
  const std::shared_ptr<apriltag_family_t> fam = apriltag_family(family);  // keeps its destroy
  if (!fam) return std::nullopt;
  TagFamily f;
  f.name = family;
  f.owner = "libapriltag";
  f.codes = static_cast<int>(fam->ncodes);
  f.total_width = static_cast<int>(fam->total_width);
  f.width_at_border = static_cast<int>(fam->width_at_border);
  f.image = [fam](int code) {
    image_u8_t* im = apriltag_to_image(fam.get(), code);
    const int w = static_cast<int>(fam->total_width);
    std::vector<bool> cells(static_cast<size_t>(w * w));
    for (int r = 0; r < w; ++r)
      for (int c = 0; c < w; ++c) cells[static_cast<size_t>(r * w + c)] = im->buf[r * im->stride + c] < 128;
    // Debian's libapriltag exports no image_u8_destroy; the image is two callocs (image_u8_create_stride).
    std::free(im->buf);
    std::free(im);
    return cells;
  };
  return f;
}

}  // namespace waymark::exports
