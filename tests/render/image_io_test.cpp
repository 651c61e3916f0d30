#include <gtest/gtest.h>

#include <filesystem>

#include "ccsim/render/image_io.hpp"
#include "test_support.hpp"

namespace ccsim::render {
namespace {

Image patternImage(int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t o = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x) * 4;
      image.rgba[o + 0] = static_cast<std::uint8_t>(x * 255 / (width - 1));
      image.rgba[o + 1] = static_cast<std::uint8_t>(y * 255 / (height - 1));
      image.rgba[o + 2] = static_cast<std::uint8_t>((x * 7 + y * 13) & 0xff);
      image.rgba[o + 3] = static_cast<std::uint8_t>(255 - (x & 0x3f));
    }
  }
  return image;
}

TEST(ImageIo, PngRoundTripIsExact) {
  ccsim::test::TempDir dir;
  const Image image = patternImage(37, 21);
  for (int level : {0, 1, 9}) {
    const std::string path = (dir.path() / ("round_" + std::to_string(level) + ".png")).string();
    writePng(path, image, level);
    EXPECT_TRUE(std::filesystem::exists(path));
    EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
    const Image back = readPng(path);
    EXPECT_EQ(back.width, image.width);
    EXPECT_EQ(back.height, image.height);
    EXPECT_EQ(back.rgba, image.rgba) << "level " << level;
  }
}

TEST(ImageIo, WriteIntoMissingDirectoryThrowsNamingPath) {
  const std::string path = "/nonexistent-ccsim-dir/out.png";
  try {
    writePng(path, patternImage(4, 4));
    FAIL() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(ImageIo, RejectsInconsistentImage) {
  ccsim::test::TempDir dir;
  Image bad = patternImage(4, 4);
  bad.rgba.pop_back();
  EXPECT_THROW(writePng((dir.path() / "bad.png").string(), bad), OutputError);
  EXPECT_THROW(writePng((dir.path() / "lvl.png").string(), patternImage(4, 4), 12), OutputError);
}

TEST(ImageIo, ReadMissingOrCorruptThrowsNamingPath) {
  ccsim::test::TempDir dir;
  const auto corrupt = dir.write("corrupt.png", "not a png at all");
  for (const std::string& path : {(dir.path() / "missing.png").string(), corrupt.string()}) {
    try {
      readPng(path);
      ADD_FAILURE() << "no OutputError for " << path;
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ccsim::render
