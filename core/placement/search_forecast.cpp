#include "core/placement/search_forecast.hpp"

namespace waymark::placement {

double SearchForecast::left(int landmarks, int first_left, int later_left, int analyses_left) const {
  const int timed = moved_ + failed_;
  if (timed == 0) return -1.0;
  const double mean = (moved_s_ + failed_s_) / timed, failed = failed_ > 0 ? failed_s_ / failed_ : mean;
  const double share = static_cast<double>(moved_) / timed;
  if (later_left < 0) later_left = static_cast<int>(landmarks * std::min(1.0, 3.0 * share));
  const double analyses = analysis_known_ ? analyses_left * per_landmark_analysis_ * landmarks : 0.0;
  return first_left * mean + later_left * failed + analyses;
}

}  // namespace waymark::placement
