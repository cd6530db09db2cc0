#pragma once
// Text and attribute values for XML (SVG, ROS 2 launch files, SDFormat worlds): the five characters
// that would end them escaped.
#include <string>

namespace waymark::base {

inline std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  return out;
}

}  // namespace waymark::base
