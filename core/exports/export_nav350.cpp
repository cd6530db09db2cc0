// SICK NAV350 reflector layout: the text of the .imk files SOPAS ET stores, one reflector a line.
#include <cmath>

#include "core/exports/export_plan.hpp"

namespace waymark::exports::detail {

std::string nav350_layout(const installation::InstallationList& list, const Nav350Options& o) {
  // The header line SOPAS writes (readers such as sick_scan_xd skip it), then per reflector
  // globID x_mm y_mm type subtype size_mm layer, integers. globID is the marker's number on the plan, so
  // plan, list and layout agree.
  std::string s = "globID x_mm y_mm type subtype size_mm layer1\n";
  for (const auto& r : list.rows) {
    s += std::to_string(r.number) + " " + std::to_string(std::llround(r.x * 1000.0)) + " " +
         std::to_string(std::llround(r.y * 1000.0)) + " " + std::to_string(o.type) + " " + std::to_string(o.subtype) +
         " " + std::to_string(std::llround(o.size_mm)) + " " + std::to_string(o.layer) + "\n";
  }
  return s;
}

std::vector<std::string> nav350_notes(const project::Project& p, const installation::InstallationList& list) {
  std::vector<std::string> notes;
  // A NAV350 sees reflectors in its scan plane; a plan made for another sensor says nothing about it.
  if (p.robot.name.find("nav350") == std::string::npos)
    notes.push_back("the plan's sensor profile is \"" + (p.robot.name.empty() ? std::string("custom") : p.robot.name) +
                    "\", not a laser scanner's (sick-nav350): the guarantee was not checked for reflectors");
  bool high = false;
  for (const auto& r : list.rows) high = high || (r.height && *r.height > 3.0);
  notes.push_back(std::string("NAV350 reflectors are mounted in the scanner's plane (on walls, posts or racks), not on "
                              "a ceiling") +
                  (high ? "; this plan puts markers above 3 m" : ""));
  return notes;
}

}  // namespace waymark::exports::detail
