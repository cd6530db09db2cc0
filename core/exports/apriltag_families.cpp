#include "core/exports/apriltag_families.hpp"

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

}  // namespace waymark::exports
