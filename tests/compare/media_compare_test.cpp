#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "ccsim/compare/media.hpp"
#include "media_test_support.hpp"
#include "test_support.hpp"

namespace ccsim::compare {
namespace {

namespace fs = std::filesystem;
using test::pattern;

TEST(ImageMetric, CountsPixelsOverTheThresholdAndBoundsEveryDifference) {
  const Image a = pattern(200, 100);
  Image b = a;
  b.rgba[(10 * 200 + 20) * 4 + 1] = static_cast<std::uint8_t>(b.rgba[(10 * 200 + 20) * 4 + 1] + 12);  // at threshold
  b.rgba[(30 * 200 + 150) * 4 + 2] = static_cast<std::uint8_t>(b.rgba[(30 * 200 + 150) * 4 + 2] + 13);  // over it
  const ImageDiff d = compareImages(b, a, 12);
  EXPECT_TRUE(d.same_size);
  EXPECT_FALSE(d.identical);
  EXPECT_EQ(d.pixels_over, 1) << "a difference of exactly the threshold does not count";
  EXPECT_DOUBLE_EQ(d.fraction_over, 1.0 / 20000.0);
  EXPECT_EQ(d.max_channel_diff, 13);
  EXPECT_EQ(d.min_x, 20);
  EXPECT_EQ(d.max_x, 150);
  EXPECT_EQ(d.min_y, 10);
  EXPECT_EQ(d.max_y, 30);
  // PSNR over RGB: two channel errors (12² + 13²) over 3 · 20000 channels.
  EXPECT_NEAR(d.psnr_db, 10.0 * std::log10(255.0 * 255.0 / ((144.0 + 169.0) / 60000.0)), 1e-9);
  EXPECT_TRUE(withinTolerance(d, ImageTolerance{}));
  // 10 log10(255² · 60000 / 313) = 70.96 dB.
  EXPECT_TRUE(withinTolerance(d, ImageTolerance{12, 1e-4, 70.0}));
  EXPECT_FALSE(withinTolerance(d, ImageTolerance{12, 1e-4, 71.0}));
  const ImageDiff d0 = compareImages(b, a, 0);
  EXPECT_EQ(d0.pixels_over, 2) << "threshold 0: both changed pixels count";
  EXPECT_TRUE(withinTolerance(d0, ImageTolerance{0, 1e-4, 0.0})) << "2 of 20000 is exactly the fraction allowed";
  EXPECT_FALSE(withinTolerance(d0, ImageTolerance{0, 5e-5, 0.0}));
}

TEST(ImageMetric, DiffImageIsFourTimesTheDifferenceWithOpaqueAlpha) {
  const Image a = pattern(8, 8);
  Image b = a;
  b.rgba[0] = static_cast<std::uint8_t>(a.rgba[0] + 10);
  b.rgba[5] = static_cast<std::uint8_t>(a.rgba[5] - 60);
  const Image d = diffImage(b, a);
  EXPECT_EQ(d.rgba[0], 40);
  EXPECT_EQ(d.rgba[5], 240);
  EXPECT_EQ(d.rgba[1], 0);
  EXPECT_EQ(d.rgba[3], 255);
  Image c = a;
  c.rgba[0] = static_cast<std::uint8_t>(a.rgba[0] + 100);
  EXPECT_EQ(diffImage(c, a).rgba[0], 255) << "clipped";
}

class ImageFiles : public ::testing::Test {
 protected:
  ccsim::test::TempDir dir;
  std::string png(const std::string& name, const Image& im) {
    const std::string p = (dir.path() / name).string();
    render::writePng(p, im);
    return p;
  }
};

TEST_F(ImageFiles, OnePixelChangeIsWithinTheGoldenMetric) {
  // 200 × 100 = 20000 pixels: one pixel is 5e-5 of them, under the golden 1e-4.
  const Image a = pattern(200, 100);
  Image b = a;
  test::fill(b, 77, 33, 1, 1, 255, 0, 255);
  const FileResult r = compareImageFiles(png("a.png", a), png("b.png", b), "fig8.png", ImageTolerance{}, {});
  EXPECT_EQ(r.verdict, Verdict::Pass) << r.line();
  EXPECT_NE(r.message.find("200x100, 1 pixel over 12 (0.005 %, allowed 0.01 %)"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("box x 77..77, y 33..33"), std::string::npos) << r.message;
}

TEST_F(ImageFiles, ALargerChangeFailsWithItsBoxAndWritesTheDiffImages) {
  const Image a = pattern(200, 100);
  Image b = a;
  test::fill(b, 50, 20, 10, 10, 255, 255, 255);  // 100 pixels: 0.5 %
  const fs::path diffs = dir.path() / "diffs";
  const FileResult r =
      compareImageFiles(png("a.png", a), png("b.png", b), "snapshots/frame_000005.png", ImageTolerance{}, {diffs});
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("100 pixels over 12 (0.5 %, allowed 0.01 %)"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("box x 50..59, y 20..29"), std::string::npos) << r.message;
  const fs::path stem = diffs / "snapshots" / "frame_000005";
  ASSERT_TRUE(fs::exists(stem.string() + ".diff.png")) << r.message;
  EXPECT_NE(r.message.find(stem.string() + ".diff.png"), std::string::npos) << r.message;
  EXPECT_EQ(render::readPng(stem.string() + ".actual.png").rgba, b.rgba);
  EXPECT_EQ(render::readPng(stem.string() + ".expected.png").rgba, a.rgba);
  EXPECT_EQ(render::readPng(stem.string() + ".diff.png").rgba, diffImage(b, a).rgba);
  const Json& box = *r.data.find("diff")->find("box");
  EXPECT_EQ(box.find("min_x")->asNumber(), 50);
  EXPECT_EQ(box.find("max_y")->asNumber(), 29);
}

TEST_F(ImageFiles, SizeMismatchFailsAndCorruptFilesAreErrors) {
  const std::string a = png("a.png", pattern(20, 10)), b = png("b.png", pattern(22, 10));
  const FileResult r = compareImageFiles(a, b, "fig8.png", ImageTolerance{}, {});
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_EQ(r.message, "sizes differ: REF 20x10, NEW 22x10");
  const std::string bad = dir.write("bad.png", "not a png").string();
  const FileResult e = compareImageFiles(a, bad, "fig8.png", ImageTolerance{}, {});
  EXPECT_EQ(e.verdict, Verdict::Error);
  EXPECT_NE(e.message.find("bad.png"), std::string::npos) << e.message;
}

TEST_F(ImageFiles, ByteIdenticalFilesPassWithoutDecoding) {
  const std::string a = dir.write("a.png", "same bytes, not even a PNG").string();
  const std::string b = dir.write("b.png", "same bytes, not even a PNG").string();
  const FileResult r = compareImageFiles(a, b, "fig8.png", ImageTolerance{}, {});
  EXPECT_EQ(r.line(), "PASS fig8.png (byte-identical)");
}

TEST_F(ImageFiles, AVideoWithAChangedFrameFailsNamingTheFrame) {
  const std::string a = (dir.path() / "a.mp4").string(), b = (dir.path() / "b.mp4").string();
  test::writeVideo(a, 10);
  test::writeVideo(b, 10, 6);
  const FileResult r = compareVideoFiles(a, b, "video.mp4", ImageTolerance{}, {dir.path() / "diffs"});
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("10 frames 64x48; 1 frame outside tolerance (6), the first frame 6 (t = 0.6 s)"),
            std::string::npos)
      << r.message;
  EXPECT_EQ(r.data.find("first_failing_frame")->asNumber(), 6);
  EXPECT_EQ(r.data.find("frames_outside")->asNumber(), 1);
  EXPECT_TRUE(fs::exists(dir.path() / "diffs" / "video.frame_000006.diff.png"));
  // The changed block is 20 × 16 of 64 × 48 pixels; chroma subsampling spreads its edge by at most a pixel.
  const Json& box = *r.data.find("worst")->find("box");
  EXPECT_GE(box.find("min_x")->asNumber(), 28);
  EXPECT_LE(box.find("max_x")->asNumber(), 51);
}

TEST_F(ImageFiles, VideosOfTheSameFramesPassAndFrameCountsMustMatch) {
  const std::string a = (dir.path() / "a.mp4").string(), b = (dir.path() / "b.mp4").string(),
                    c = (dir.path() / "c.mp4").string();
  test::writeVideo(a, 10);
  test::writeVideo(b, 10);
  EXPECT_EQ(compareVideoFiles(a, b, "video.mp4", ImageTolerance{}, {}).line(), "PASS video.mp4 (byte-identical)");
  test::writeVideo(c, 9);
  const FileResult r = compareVideoFiles(a, c, "video.mp4", ImageTolerance{}, {});
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NE(r.message.find("REF has 10 frames, NEW 9"), std::string::npos) << r.message;
  const FileResult e = compareVideoFiles(a, dir.write("x.mp4", "garbage").string(), "video.mp4", ImageTolerance{}, {});
  EXPECT_EQ(e.verdict, Verdict::Error) << e.line();
}

}  // namespace
}  // namespace ccsim::compare
