// SICK NAV350 reflector layout: the public text format of its layout files, one reflector a line.
#include <cmath>

#include "core/io/export_plan.hpp"

namespace waymark::io::detail {

std::string nav350_layout(const InstallationList& list, const Nav350Options& o) {
  // One reflector a line: globID x_mm y_mm type subtype size_mm layer (integers, as the NAV350 layout
  // files carry them). globID is the marker's number on the plan, so plan, list and layout agree.
  std::string s;
  for (const auto& r : list.rows) {
    s += std::to_string(r.number) + " " + std::to_string(std::llround(r.x * 1000.0)) + " " +
         std::to_string(std::llround(r.y * 1000.0)) + " " + std::to_string(o.type) + " " + std::to_string(o.subtype) +
         " " + std::to_string(std::llround(o.size_mm)) + " " + std::to_string(o.layer) + "\n";
  }
  return s;
}

}  // namespace waymark::io::detail
