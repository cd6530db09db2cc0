#include "core/exports/aruco_dictionaries.hpp"

#include <opencv2/aruco.hpp>
#include <opencv2/core/version.hpp>

#include <memory>

#include "core/installation/marker_codes.hpp"

namespace waymark::exports {

std::optional<TagFamily> aruco_tag_family(const std::string& family) {
  if (family.rfind("aruco_", 0) != 0) return std::nullopt;
  const int id = installation::opencv_dictionary(family);
  if (id < 0) return std::nullopt;
    // OpenCV 4.7 moved the module into objdetect: a dictionary by value, generateImageMarker. Debian 12 has 4.6.
#if CV_VERSION_MAJOR > 4 || (CV_VERSION_MAJOR == 4 && CV_VERSION_MINOR >= 7)
  const auto dict = std::make_shared<const cv::aruco::Dictionary>(cv::aruco::getPredefinedDictionary(id));
  auto draw = [dict](int code, int side, cv::Mat& img) { cv::aruco::generateImageMarker(*dict, code, side, img, 1); };
#else
  const cv::Ptr<cv::aruco::Dictionary> dict = cv::aruco::getPredefinedDictionary(id);
  auto draw = [dict](int code, int side, cv::Mat& img) { cv::aruco::drawMarker(dict, code, side, img, 1); };
#endif
  const int data = dict->markerSize;
  TagFamily f;
  f.name = family;
  f.owner = "OpenCV's ArUco module";
  f.codes = dict->bytesList.rows;
  f.width_at_border = data + 2;
  f.total_width = data + 4;
  f.image = [draw, w = f.total_width](int code) {
    // One pixel a cell: OpenCV draws the black border and the data, exactly as its detector reads them.
    cv::Mat marker;
    draw(code, w - 2, marker);
    std::vector<bool> cells(static_cast<size_t>(w * w), false);
    for (int r = 0; r < marker.rows; ++r)
      for (int c = 0; c < marker.cols; ++c)
        cells[static_cast<size_t>((r + 1) * w + c + 1)] = marker.at<unsigned char>(r, c) < 128;
    return cells;
  };
  return f;
}

}  // namespace waymark::exports
