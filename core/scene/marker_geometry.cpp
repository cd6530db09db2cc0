#include "core/scene/marker_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace waymark::scene {

MarkerGeometry marker_geometry(const Marker& m, const Point& c) {
  MarkerGeometry g;
  g.fill = m.fill;
  g.outline = m.outline;
  const double h = 0.5 * m.size;
  switch (m.shape) {
    case MarkerShape::triangle: {
      const double s = h * std::sqrt(3.0) / 2.0;  // half the side of the triangle inscribed in radius h
      g.points = {{c.x(), c.y() - h}, {c.x() + s, c.y() + 0.5 * h}, {c.x() - s, c.y() + 0.5 * h}};
      break;
    }
    case MarkerShape::circle:
      g.kind = MarkerGeometry::Kind::circle;
      g.centre = c;
      g.radius = h;
      break;
    case MarkerShape::square:
      g.points = {{c.x() - h, c.y() - h}, {c.x() + h, c.y() - h}, {c.x() + h, c.y() + h}, {c.x() - h, c.y() + h}};
      break;
    case MarkerShape::diamond:
      g.points = {{c.x(), c.y() - h}, {c.x() + h, c.y()}, {c.x(), c.y() + h}, {c.x() - h, c.y()}};
      break;
    case MarkerShape::cross:
      g.kind = MarkerGeometry::Kind::strokes;
      g.points = {{c.x() - h, c.y() - h}, {c.x() + h, c.y() + h}, {c.x() + h, c.y() - h}, {c.x() - h, c.y() + h}};
      if (visible(m.fill)) g.outline = {m.fill, std::max(m.outline.width, 1.5f)};
      g.fill = none;
      break;
    case MarkerShape::arrow:
    case MarkerShape::tag: {
      const double ca = std::cos(m.angle), sa = -std::sin(m.angle);  // screen y points down
      auto at = [&](double along, double across) {
        return Point(c.x() + along * ca - across * sa, c.y() + along * sa + across * ca);
      };
      if (m.shape == MarkerShape::arrow)
        g.points = {at(h, 0), at(-h, 0.7 * h), at(-h, -0.7 * h)};
      else  // the square's top edge at 0.4 h, its point at h: the apex gives the angle exactly
        g.points = {at(h, 0), at(0.4 * h, -0.75 * h), at(-h, -0.75 * h), at(-h, 0.75 * h), at(0.4 * h, 0.75 * h)};
      break;
    }
  }
  return g;
}

}  // namespace waymark::scene
