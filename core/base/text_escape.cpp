#include "core/base/text_escape.hpp"

#include <cstdio>

namespace waymark::base {
namespace {

// The code point of the UTF-8 sequence at s[i], advancing i past it; 0xFFFD for a byte that starts none.
char32_t next_code_point(const std::string& s, size_t& i) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  int n = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
  if (n < 0 || i + n >= s.size()) return ++i, 0xFFFD;
  char32_t u = n == 0 ? c : (c & (0x3F >> n));
  for (int k = 1; k <= n; ++k) {
    if ((b(i + k) & 0xC0) != 0x80) return ++i, 0xFFFD;
    u = (u << 6) | (b(i + k) & 0x3F);
  }
  static const char32_t least[] = {0, 0x80, 0x800, 0x10000};
  i += n + 1;
  if (u < least[n] || (u >= 0xD800 && u <= 0xDFFF) || u > 0x10FFFF) return 0xFFFD;  // overlong, surrogate
  return u;
}

std::string dxf_escape(char32_t u) {
  char b[12];
  std::snprintf(b, sizeof b, "\\U+%04X", static_cast<unsigned>(u));
  return b;
}

}  // namespace

std::string dxf_text(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    char32_t u = next_code_point(s, i);
    if (u == '\\' && i + 1 < s.size() && (s[i] == 'U' || s[i] == 'u') && s[i + 1] == '+')
      out += dxf_escape(u);
    else if (u < 0x80)
      out += (u == '\n' || u == '\r' || u == '\t' || is_control(static_cast<unsigned char>(u))) ? ' '
                                                                                             : static_cast<char>(u);
    else if (u >= 0xA0 && u <= 0xFF)
      out += static_cast<char>(u);  // cp1252 agrees with Latin-1 here
    else
      out += dxf_escape(u > 0xFFFF ? 0xFFFD : u);
  }
  return out;
}

}  // namespace waymark::base
