#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "core/model/area.hpp"

namespace waymark::model {
namespace {

Point direction(double deg) {
  const double rad = deg * std::numbers::pi / 180.0;
  return {std::cos(rad), std::sin(rad)};
}

// A crossing on the lane it is met from: where along it, and the lane it turns onto with where along that.
struct Meet {
  size_t from = 0, to = 0;
  double s = 0.0, t = 0.0;
};

// Every crossing of two turn lanes of different lines, seen from each of the two (and from both senses).
std::vector<Meet> meets(const Area& area, const std::vector<Lane>& lanes, int every) {
  std::map<std::pair<int, int>, std::vector<size_t>> on_line;  // (heading index, k) -> turn lanes
  for (size_t i = 0; i < lanes.size(); ++i)
    if (lanes[i].k % every == 0) on_line[{lanes[i].heading_index, lanes[i].k}].push_back(i);
  const int half = area.headings / 2;  // H and H + 180 share their lines
  const double w = area.lane_spacing;
  std::vector<Meet> out;
  for (const auto& line : on_line)
    for (size_t i : line.second) {
      const Lane& l = lanes[i];
      const Point d = direction(l.heading_deg);
      for (int j = 0; j < area.headings; ++j) {
        if (j % half == l.heading_index % half) continue;
        const Point d2 = direction(360.0 * j / area.headings), n2(-d2.y(), d2.x());
        const double u0 = n2.dot(l.a), u1 = n2.dot(l.b);
        for (int k = static_cast<int>(std::ceil(std::min(u0, u1) / w));
             k <= static_cast<int>(std::floor(std::max(u0, u1) / w)); ++k) {
          if (k % every != 0) continue;
          const auto other = on_line.find({j, k});
          if (other == on_line.end()) continue;
          const double s = (k * w - u0) / n2.dot(d);
          if (s < min_turn_leg || s > l.length() - min_turn_leg) continue;
          const Point c = l.a + s * d;
          for (size_t o : other->second) {
            const double t = d2.dot(c - lanes[o].a);
            if (t >= min_turn_leg && t <= lanes[o].length() - min_turn_leg) out.push_back({i, o, s, t});
          }
        }
      }
    }
  return out;
}

// The cuts of one lane: 0, the midpoints between its distinct crossings, its length.
std::vector<double> cuts_of(std::vector<double> s, double length) {
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end(), [](double x, double y) { return y - x < 1e-9; }), s.end());
  std::vector<double> out{0.0};
  for (size_t i = 0; i + 1 < s.size(); ++i) out.push_back(0.5 * (s[i] + s[i + 1]));
  out.push_back(length);
  return out;
}

// The cut before and after `s` on a lane with these cuts.
std::pair<double, double> around(const std::vector<double>& cuts, double s) {
  const auto hi = std::upper_bound(cuts.begin(), cuts.end(), s);
  return {*(hi - 1), *hi};
}

}  // namespace

int turn_line_every(const Area& area) {
  // With more directions than 4 lines, each line crosses more of the others: turns are kept as many per square
  // metre as with 8 headings by spacing the turn lines wider.
  const double lines = 0.5 * area.headings;
  return std::max(1, static_cast<int>(std::lround(turn_spacing * std::max(1.0, lines / 4.0) / area.lane_spacing)));
}

Lattice lattice_with_turns(const Area& area, const Obstacles& obstacles, double radius) {
  Lattice out;
  const std::vector<Lane> lanes = lane_lattice(area, obstacles, radius);
  if (area.headings < 2) {
    out.lanes = lanes;
    return out;
  }
  std::vector<Meet> all = meets(area, lanes, turn_line_every(area));
  std::vector<std::vector<double>> at(lanes.size());
  for (const auto& m : all) at[m.from].push_back(m.s), at[m.to].push_back(m.t);
  std::vector<std::vector<double>> cuts(lanes.size());
  for (size_t i = 0; i < lanes.size(); ++i) {
    cuts[i] = cuts_of(std::move(at[i]), lanes[i].length());
    const Point d = direction(lanes[i].heading_deg);
    for (size_t c = 0; c + 1 < cuts[i].size(); ++c) {
      Lane piece = lanes[i];
      piece.a = lanes[i].a + cuts[i][c] * d, piece.b = lanes[i].a + cuts[i][c + 1] * d;
      out.lanes.push_back(piece);
    }
  }
  std::sort(all.begin(), all.end(), [&](const Meet& x, const Meet& y) {
    if (x.from != y.from) return x.from < y.from;
    if (x.s != y.s) return x.s < y.s;
    return x.to < y.to;
  });
  for (const auto& m : all) {
    const Lane& l = lanes[m.from];
    const Lane& o = lanes[m.to];
    const Point d = direction(l.heading_deg), d2 = direction(o.heading_deg);
    LaneTurn turn{l.heading_index, o.heading_index, l.heading_deg, o.heading_deg};
    turn.a = l.a + around(cuts[m.from], m.s).first * d;
    turn.c = l.a + m.s * d;
    turn.b = o.a + around(cuts[m.to], m.t).second * d2;
    out.turns.push_back(turn);
  }
  return out;
}

}  // namespace waymark::model
