// libFuzzer target: see waymark::fuzz::label_formats in front_ends.hpp (shared with the regression replay test).
#include "tests/fuzz/front_ends.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  waymark::fuzz::label_formats(data, size);
  return 0;
}
