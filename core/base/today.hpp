#pragma once
// Today's date (UTC, ISO 8601 "2026-12-16"): what a title block says when the project names no date.
#include <ctime>
#include <string>

namespace waymark::base {

inline std::string today_utc() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char b[16];
  std::strftime(b, sizeof b, "%Y-%m-%d", &tm);
  return b;
}

}  // namespace waymark::base
