#pragma once
// T4 with a landmark every 2.5 m along the sweep lines (not a placement: a fixed, known layout), shared
// by the scene and the render tests.
#include <string>

#include "core/project/project_file.hpp"

namespace waymark::test_support {

inline project::Project t4_with_landmarks() {
  auto p = project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/t4-sweep-range-bearing.json").project;
  p.landmarks.clear();
  int id = 1;
  for (double y : {2.0, 4.75, 7.5, 10.25, 13.0})
    for (double x = 2.0; x <= 13.0; x += 2.5) {
      project::Landmark l;
      l.id = std::to_string(id++);
      l.id.insert(l.id.begin(), 'L');  // not "L" + s: GCC 12 warns falsely (-Wrestrict)
      l.x = x;
      l.y = y + 0.6;
      p.landmarks.push_back(l);
    }
  return p;
}

}  // namespace waymark::test_support
