#pragma once
// A binary PGM (P5, maxval 255) as pdftoppm -gray and netpbm write it, read for libapriltag's detector
// (Debian's libapriltag exports no PNM reader).
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace waymark::test_support {

struct Gray {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;
};

inline Gray read_pgm(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int maxval = 0;
  Gray g;
  in >> magic >> g.width >> g.height >> maxval;
  in.get();
  EXPECT_EQ(magic, "P5") << path;
  EXPECT_EQ(maxval, 255) << path;
  g.pixels.resize(static_cast<size_t>(g.width) * g.height);
  in.read(reinterpret_cast<char*>(g.pixels.data()), static_cast<std::streamsize>(g.pixels.size()));
  EXPECT_TRUE(in) << path;
  return g;
}

}  // namespace waymark::test_support
