#include "core/estimation/coverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace waymark::estimation {

int CoverageMap::covered() const {
  return static_cast<int>(std::count_if(worst.begin(), worst.end(), [](float w) { return !std::isnan(w); }));
}

int CoverageMap::failing() const {
  int n = 0;
  for (size_t i = 0; i < worst.size(); ++i) n += !std::isnan(worst[i]) && (worst[i] > 1.0f || blind[i]) ? 1 : 0;
  return n;
}

std::vector<CoverageMap> coverage_maps(const project::Project& p, const ProjectAnalysis& a) {
  std::vector<CoverageMap> out(p.areas.size());
  for (size_t i = 0; i < p.areas.size(); ++i) {
    const auto& area = p.areas[i];
    CoverageMap& m = out[i];
    m.area = area.name;
    m.cell = area.lane_spacing;
    Eigen::Vector2d lo = area.outline.front(), hi = lo;
    for (const auto& q : area.outline) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    // Cells on the lattice of the lanes' spacing, from the site's origin, so that a lane runs through a row.
    const Eigen::Vector2d first = (lo / m.cell).array().floor().matrix() * m.cell;
    m.origin = first - Eigen::Vector2d::Constant(0.5 * m.cell);
    m.nx = static_cast<int>(std::ceil((hi.x() - m.origin.x()) / m.cell));
    m.ny = static_cast<int>(std::ceil((hi.y() - m.origin.y()) / m.cell));
    m.worst.assign(static_cast<size_t>(m.nx) * m.ny, std::numeric_limits<float>::quiet_NaN());
    m.blind.assign(m.worst.size(), 0);
  }
  for (const auto& ta : a.trajectories) {
    if (ta.lin.area < 0 || !ta.broken.empty()) continue;
    CoverageMap& m = out[static_cast<size_t>(ta.lin.area)];
    const int need = ta.lin.profile.min_visible;
    for (int t = 0; t <= ta.trajectory.T() && t < static_cast<int>(ta.apriori.a.size()); ++t) {
      const Eigen::Vector2d q = ta.trajectory.x[t].head<2>();
      const int ix = static_cast<int>(std::floor((q.x() - m.origin.x()) / m.cell));
      const int iy = static_cast<int>(std::floor((q.y() - m.origin.y()) / m.cell));
      if (ix < 0 || iy < 0 || ix >= m.nx || iy >= m.ny) continue;
      const size_t c = static_cast<size_t>(iy) * m.nx + ix;
      const float ratio =
          static_cast<float>(guarantee_bound(ta.lin, t, ta.apriori.a[t], ta.carry_at(t)) / ta.lin.d_max[t]);
      m.worst[c] = std::isnan(m.worst[c]) ? ratio : std::max(m.worst[c], ratio);
      if (t > 0 && need > 0 && t < static_cast<int>(ta.apriori.seen.size()) && ta.apriori.seen[t] < need)
        m.blind[c] = 1;
    }
  }
  return out;
}

}  // namespace waymark::estimation
