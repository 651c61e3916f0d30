#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ccsim/render/image_io.hpp"
#include "ccsim/render/renderer.hpp"
#include "render_test_support.hpp"
#include "test_support.hpp"

namespace ccsim::render {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kFps = 10;
constexpr int kFrames = 15;

VideoConfig videoConfig() {
  VideoConfig config;
  config.width = kWidth;
  config.height = kHeight;
  config.fps = kFps;
  config.crf = 18;
  config.preset = "veryfast";
  config.threads = 1;
  return config;
}

TEST(VideoWriter, EncodesTaggedH264WithExactFrameCountAndDuration) {
  ccsim::test::TempDir dir;
  const std::string path = (dir.path() / "clip.mp4").string();
  Renderer renderer(test::makeConfig(kWidth, kHeight));
  SceneSnapshot scene = test::makeTestScene();
  Image first_frame;
  {
    VideoWriter writer(path, videoConfig());
    for (int k = 0; k < kFrames; ++k) {
      scene.t_s = static_cast<double>(k) / kFps;
      scene.bodies[0].position_m[0] = -0.8 + 0.05 * k;
      const Image& frame = renderer.render(scene);
      if (k == 0) first_frame = frame;
      writer.addFrame(frame);
    }
    EXPECT_EQ(writer.framesWritten(), kFrames);
    EXPECT_TRUE(std::filesystem::exists(path + ".partial"));
    EXPECT_FALSE(std::filesystem::exists(path));
    writer.finish();
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  ASSERT_TRUE(std::filesystem::exists(path));

  const VideoProbe probe = probeVideo(path);
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.width, kWidth);
  EXPECT_EQ(probe.height, kHeight);
  EXPECT_EQ(probe.frames, kFrames);
  // Container duration: exactly frames / fps, allowing one tick of the mp4 track time base (1/10240 s here)
  // plus the microsecond rounding of AVFormatContext::duration.
  EXPECT_NEAR(probe.duration_s, static_cast<double>(kFrames) / kFps, 1.0 / 10240 + 1e-6);
  EXPECT_NEAR(probe.fps, kFps, 1e-9);
  EXPECT_EQ(probe.color_primaries, "bt709");

  const Image decoded = decodeFirstFrame(path);
  ASSERT_EQ(decoded.width, kWidth);
  ASSERT_EQ(decoded.height, kHeight);
  const double psnr = test::psnrRgb(decoded, first_frame);
  EXPECT_GT(psnr, 30.0) << "first decoded frame vs first input frame";
  std::cout << "first frame PSNR " << psnr << " dB\n";
}

// The top-level ISO BMFF boxes of an mp4, in file order (ISO/IEC 14496-12 §4.2: 32-bit big-endian size, then the
// four-character type; size 1 means a 64-bit size follows).
std::vector<std::string> topLevelBoxes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> b{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::vector<std::string> boxes;
  std::uint64_t at = 0;
  while (at + 8 <= b.size()) {
    std::uint64_t size = (std::uint64_t{b[at]} << 24) | (std::uint64_t{b[at + 1]} << 16) | (std::uint64_t{b[at + 2]} << 8) | b[at + 3];
    boxes.emplace_back(reinterpret_cast<const char*>(&b[at + 4]), 4);
    if (size == 1 && at + 16 <= b.size()) {
      size = 0;
      for (int i = 0; i < 8; ++i) size = (size << 8) | b[at + 8 + static_cast<std::uint64_t>(i)];
    }
    if (size < 8) break;
    at += size;
  }
  EXPECT_EQ(at, b.size()) << "the boxes tile the file";
  return boxes;
}

// MP4s are written with faststart: the index (moov) precedes the media data (mdat), so a player or a
// browser starts before it has the whole file.
TEST(VideoWriter, WritesTheIndexBeforeTheMediaData) {
  ccsim::test::TempDir dir;
  const std::string path = (dir.path() / "clip.mp4").string();
  Renderer renderer(test::makeConfig(kWidth, kHeight));
  const SceneSnapshot scene = test::makeTestScene();
  VideoWriter writer(path, videoConfig());
  for (int k = 0; k < 3; ++k) writer.addFrame(renderer.render(scene));
  writer.finish();
  const auto boxes = topLevelBoxes(path);
  const auto moov = std::find(boxes.begin(), boxes.end(), "moov"), mdat = std::find(boxes.begin(), boxes.end(), "mdat");
  ASSERT_NE(moov, boxes.end());
  ASSERT_NE(mdat, boxes.end());
  EXPECT_LT(moov - boxes.begin(), mdat - boxes.begin());
  EXPECT_EQ(probeVideo(path).frames, 3);
}

TEST(VideoWriter, DestroyedWithoutFinishLeavesNoFile) {
  ccsim::test::TempDir dir;
  const std::string path = (dir.path() / "abandoned.mp4").string();
  {
    VideoWriter writer(path, videoConfig());
    Image frame;
    frame.width = kWidth;
    frame.height = kHeight;
    frame.rgba.assign(static_cast<std::size_t>(kWidth) * kHeight * 4, 128);
    for (int k = 0; k < 3; ++k) writer.addFrame(frame);
    EXPECT_TRUE(std::filesystem::exists(path + ".partial"));
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  EXPECT_TRUE(ccsim::test::isEmptyOrMissing(dir.path()));
}

TEST(VideoWriter, RejectsOddOrEmptySizeAndBadFps) {
  ccsim::test::TempDir dir;
  const std::string path = (dir.path() / "bad.mp4").string();
  VideoConfig odd = videoConfig();
  odd.width = 321;
  EXPECT_THROW(VideoWriter(path, odd), OutputError);
  VideoConfig empty = videoConfig();
  empty.height = 0;
  EXPECT_THROW(VideoWriter(path, empty), OutputError);
  VideoConfig no_fps = videoConfig();
  no_fps.fps = 0;
  EXPECT_THROW(VideoWriter(path, no_fps), OutputError);
  EXPECT_TRUE(ccsim::test::isEmptyOrMissing(dir.path()));
}

TEST(VideoWriter, RejectsFrameOfWrongSize) {
  ccsim::test::TempDir dir;
  VideoWriter writer((dir.path() / "size.mp4").string(), videoConfig());
  Image small;
  small.width = 16;
  small.height = 16;
  small.rgba.assign(16 * 16 * 4, 0);
  EXPECT_THROW(writer.addFrame(small), OutputError);
}

TEST(VideoWriter, ProbeOfMissingFileThrows) {
  EXPECT_THROW(probeVideo("/nonexistent/clip.mp4"), OutputError);
  EXPECT_THROW(decodeFirstFrame("/nonexistent/clip.mp4"), OutputError);
}

}  // namespace
}  // namespace ccsim::render
