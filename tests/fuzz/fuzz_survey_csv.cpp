// libFuzzer target: the as-built survey CSV reader. Any input parses or is refused with waymark::Error;
// every marker it returns has finite coordinates.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "core/io/asbuilt.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    for (const auto& m : waymark::io::parse_survey_csv(text, "survey.csv"))
      if (!std::isfinite(m.x) || !std::isfinite(m.y)) std::abort();
  } catch (const waymark::Error&) {
  }
  return 0;
}
