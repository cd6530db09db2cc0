#pragma once
// printf-style formatting into a string of whatever length it needs: no fixed buffer can cut a line (and
// its newline) short, however long a name or a number is.
#include <cstdarg>
#include <cstdio>
#include <string>

namespace waymark::base {

[[gnu::format(printf, 1, 2)]] inline std::string format(const char* f, ...) {
  va_list a, b;
  va_start(a, f);
  va_copy(b, a);
  const int n = std::vsnprintf(nullptr, 0, f, a);
  va_end(a);
  std::string s(n > 0 ? static_cast<size_t>(n) : 0u, '\0');
  if (n > 0) std::vsnprintf(s.data(), s.size() + 1, f, b);
  va_end(b);
  return s;
}

}  // namespace waymark::base
