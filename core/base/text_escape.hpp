#pragma once
// Every text a user typed (a label, a name, the author) on its way into a file, made safe for that format:
// one function per format, so that no text can end a field, a line or the file it stands in.
#include <string>

namespace waymark::base {

// A control character (below U+0020, and DEL) other than tab, newline and return.
inline bool is_control(unsigned char c) { return (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F; }

// XML 1.0 text and attribute values (SVG, ROS 2 launch files, SDFormat worlds): the five characters that
// would end them escaped; tab, newline and return as character references (an attribute keeps them); the
// control characters XML 1.0 does not allow at all become U+FFFD, the replacement character.
inline std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\t': out += "&#9;"; break;
      case '\n': out += "&#10;"; break;
      case '\r': out += "&#13;"; break;
      default:
        if (is_control(static_cast<unsigned char>(c)))
          out += "\xEF\xBF\xBD";
        else
          out += c;
    }
  return out;
}

// A DXF group value is one line: a line break would start a new group code (a label "x\n0\nEOF" ends the
// drawing). Line breaks and control characters become spaces. The drawing is AC1015, whose text is in the
// code page of $DWGCODEPAGE (ANSI_1252, written by the DXF export), not UTF-8: U+00A0..U+00FF are that
// page's own bytes, every other non-ASCII character the DXF escape \U+XXXX (AutoCAD and ezdxf's recover
// decode it); a backslash that would start one is escaped too. Invalid UTF-8 and characters beyond U+FFFF
// (which \U+ cannot name) become U+FFFD.
std::string dxf_text(const std::string& s);

// A YAML double-quoted scalar: quote and backslash escaped, control characters as \xNN, so that a name
// reads back exactly.
inline std::string yaml_quoted(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\')
      out += std::string("\\") + c;
    else if (c == '\n')
      out += "\\n";
    else if (c == '\t')
      out += "\\t";
    else if (u < 0x20 || u == 0x7F)
      out += std::string("\\x") + hex[u >> 4] + hex[u & 15];
    else
      out += c;
  }
  return out + "\"";
}

// A CSV field (RFC 4180): quoted where it holds the delimiter, a quote or a line break, quotes doubled;
// control characters other than the line breaks become spaces (spreadsheets show them as boxes or stop).
inline std::string csv_field(const std::string& s, char delimiter = ',') {
  std::string clean;
  clean.reserve(s.size());
  for (const char c : s) clean += is_control(static_cast<unsigned char>(c)) || c == '\t' ? ' ' : c;
  if (clean.find_first_of(std::string(1, delimiter) + "\"\r\n") == std::string::npos) return clean;
  std::string o = "\"";
  for (const char c : clean) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

// A route's name in quotes for a table line, cut to `most` characters (with "...") so the line fits its buffer.
inline std::string quoted_name(const std::string& name, std::size_t most = 60) {
  return "\"" + (name.size() > most ? name.substr(0, most) + "..." : name) + "\"";
}

}  // namespace waymark::base
