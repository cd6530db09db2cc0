#include "core/model/region.hpp"

#include <algorithm>

namespace waymark::model {

double d_max_at(const Point& p, const std::vector<Region>& regions, double global_d_max) {
  double d = global_d_max;
  bool inside_any = false;
  for (const auto& r : regions) {
    if (contains(r.polygon, p)) {
      d = inside_any ? std::min(d, r.d_max) : r.d_max;
      inside_any = true;
    }
  }
  return d;
}

}  // namespace waymark::model
