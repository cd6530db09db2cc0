#include "core/exports/aruco_dictionaries.hpp"

#include <opencv2/aruco.hpp>

#include "core/installation/marker_codes.hpp"

namespace waymark::exports {

std::optional<TagFamily> aruco_tag_family(const std::string& family) {
  if (family.rfind("aruco_", 0) != 0) return std::nullopt;
  const int id = installation::opencv_dictionary(family);
  if (id < 0) return std::nullopt;
  const cv::Ptr<cv::aruco::Dictionary> dict =
      cv::aruco::getPredefinedDictionary(static_cast<cv::aruco::PREDEFINED_DICTIONARY_NAME>(id));
  const int data = dict->markerSize;
  TagFamily f;
  f.name = family;
  f.owner = "OpenCV's ArUco module";
  f.codes = dict->bytesList.rows;
  f.width_at_border = data + 2;
  f.total_width = data + 4;
  f.image = [dict, w = f.total_width](int code) {
    // One pixel a cell: OpenCV draws the black border and the data, exactly as its detector reads them.
    cv::Mat marker;
    cv::aruco::drawMarker(dict, code, w - 2, marker, 1);
    std::vector<bool> cells(static_cast<size_t>(w * w), false);
    for (int r = 0; r < marker.rows; ++r)
      for (int c = 0; c < marker.cols; ++c)
        cells[static_cast<size_t>((r + 1) * w + c + 1)] = marker.at<unsigned char>(r, c) < 128;
    return cells;
  };
  return f;
}

}  // namespace waymark::exports
