#pragma once
// OpenCV's ArUco detector, the one aruco_detect runs, on a grey image: each marker found with its id and
// its four corners, clockwise from the marker's own top left. OpenCV 4.7 moved the module's API into
// objdetect (a dictionary by value, an ArucoDetector); both are written here, 4.6 is Debian 12's.
#include <opencv2/aruco.hpp>
#include <opencv2/core/version.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/installation/marker_codes.hpp"
#include "support/pgm.hpp"

namespace waymark::test_support {

struct ArucoFound {
  int id;
  std::vector<cv::Point2f> corners;  // top left, top right, bottom right, bottom left of the marker itself
};

inline std::vector<ArucoFound> detect_aruco(const Gray& g, const std::string& family) {
  const cv::Mat im(g.height, g.width, CV_8UC1, const_cast<uint8_t*>(g.pixels.data()));
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  const auto dict = cv::aruco::getPredefinedDictionary(installation::opencv_dictionary(family));
#if CV_VERSION_MAJOR > 4 || (CV_VERSION_MAJOR == 4 && CV_VERSION_MINOR >= 7)
  cv::aruco::ArucoDetector(dict).detectMarkers(im, corners, ids);
#else
  cv::aruco::detectMarkers(im, dict, corners, ids);
#endif
  std::vector<ArucoFound> out;
  for (size_t i = 0; i < ids.size(); ++i) out.push_back({ids[i], corners[i]});
  return out;
}

// Whether corners (top left, top right, bottom right, bottom left of the marker) lie upright on the
// image: the marker's top edge runs left to right within a tenth of its length, and its left edge down.
inline bool upright(const std::vector<cv::Point2f>& c) {
  const cv::Point2f top = c[1] - c[0], left = c[3] - c[0];
  const double side = std::hypot(top.x, top.y);
  return top.x > 0.9 * side && std::abs(top.y) < 0.1 * side && left.y > 0.9 * side && std::abs(left.x) < 0.1 * side;
}

}  // namespace waymark::test_support
