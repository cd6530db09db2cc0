#pragma once
// A printed comparison that is visibly true: "0.5003 > 0.5000 m", never "0.50 > 0.50 m".
#include <cstdio>
#include <string>

namespace waymark::base {

// "a OP b UNIT" with the fewest decimals (2 to 6) at which the two printed numbers differ.
inline std::string compare_text(double a, const char* op, double b, const char* unit = "") {
  int digits = 2;
  for (; digits < 6; ++digits) {
    char fa[48], fb[48];
    std::snprintf(fa, sizeof fa, "%.*f", digits, a);
    std::snprintf(fb, sizeof fb, "%.*f", digits, b);
    if (std::string(fa) != fb) break;
  }
  char out[128];
  std::snprintf(out, sizeof out, "%.*f %s %.*f%s%s", digits, a, op, digits, b, *unit ? " " : "", unit);
  return out;
}

}  // namespace waymark::base
