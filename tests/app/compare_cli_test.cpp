// ccsim compare and ccsim imgdiff end to end, through the real executable: runs of a real scenario compared
// with themselves and with copies changed where the answer is known, and every exit code.
#include <gtest/gtest.h>
#include <png.h>
#include <sys/stat.h>

#include <sys/wait.h>

#include <cstdlib>
#include <cstdint>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ccsim/render/image_io.hpp"
#include "run_ccsim.hpp"
#include "test_support.hpp"

using ccsim::test::runCcsim;
using ccsim::test::sourcePath;
using ccsim::test::TempDir;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// stderr's lines.
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

bool hasLineStartingWith(const std::string& text, const std::string& prefix) {
  for (const auto& l : lines(text)) {
    if (l.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

// The smallest run directory compare accepts, with the given telemetry.
fs::path fakeRun(const TempDir& dir, const std::string& name, const std::string& telemetry = "t_s,q1_deg\n0,1\n") {
  dir.write(name + "/scenario.yaml", "simulation: {duration_s: 1}\n");
  dir.write(name + "/summary.json", "{\"timing\": {\"wall_s\": 1}}\n");
  dir.write(name + "/telemetry.csv", telemetry);
  return dir.path() / name;
}

// Replaces the n-th data row's value in `column` of a telemetry.csv (the text of every other field kept).
void setTelemetryValue(const fs::path& csv, const std::string& column, int row, const std::string& value) {
  std::vector<std::string> rows = lines(ccsim::test::readFile(csv));
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::stringstream s(l);
    for (std::string x; std::getline(s, x, ',');) f.push_back(x);
    return f;
  };
  const auto header = split(rows[0]);
  const auto col = static_cast<std::size_t>(std::find(header.begin(), header.end(), column) - header.begin());
  ASSERT_LT(col, header.size()) << column;
  auto fields = split(rows[static_cast<std::size_t>(row)]);
  fields[col] = value;
  std::string joined;
  for (std::size_t i = 0; i < fields.size(); ++i) joined += (i ? "," : "") + fields[i];
  rows[static_cast<std::size_t>(row)] = joined;
  std::ofstream out(csv, std::ios::binary | std::ios::trunc);
  for (const auto& l : rows) out << l << "\n";
}

int python(const std::string& script, const fs::path& file) {
  const int status = std::system(("python3 -c '" + script + "' " + q(file)).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(CompareCli, TwoRunsOfTheSameScenarioPassAndChangedCopiesFailNamingWhatChanged) {
  TempDir dir;
  const fs::path a = dir.path() / "a", b = dir.path() / "b", c = dir.path() / "c";
  const std::string smoke = q(sourcePath("scenarios/tests/smoke.yaml"));
  ASSERT_EQ(runCcsim("run " + smoke + " --quiet --out " + q(a)).exit_code, 0);
  ASSERT_EQ(runCcsim("run " + smoke + " --quiet --out " + q(b)).exit_code, 0);

  // Two runs: byte-identical outputs but for the wall-clock timing keys, which are not compared.
  const auto same = runCcsim("compare " + q(a) + " " + q(b) + " --report " + q(dir.path() / "same.xml"));
  EXPECT_EQ(same.exit_code, 0) << same.err;
  EXPECT_TRUE(hasLineStartingWith(same.err, "PASS telemetry.csv (33 columns, 150 rows; identical values)")) << same.err;
  EXPECT_TRUE(hasLineStartingWith(same.err, "PASS summary.json (")) << same.err;
  EXPECT_TRUE(hasLineStartingWith(same.err, "PASS video.mp4 (byte-identical)")) << same.err;
  EXPECT_TRUE(hasLineStartingWith(same.err, "PASS snapshots/frame_000010.png (byte-identical)")) << same.err;
  EXPECT_TRUE(hasLineStartingWith(same.err, "ccsim compare: PASS: 11 files")) << same.err;
  EXPECT_EQ(python("import sys, xml.etree.ElementTree as E; s=E.parse(sys.argv[1]).getroot(); "
                   "n=len(s.findall(\"testsuite/testcase\")); assert n==11 and s.get(\"failures\")==\"0\", n",
                   dir.path() / "same.xml"),
            0);

  // A copy with one telemetry value, one summary value and one snapshot block changed.
  fs::copy(b, c, fs::copy_options::recursive);
  setTelemetryValue(c / "telemetry.csv", "q2_deg", 100, "-60");  // data row 100 is t = 0.99 s
  {
    std::string s = ccsim::test::readFile(c / "summary.json");
    const std::size_t at = s.find("\"steps\": ");
    ASSERT_NE(at, std::string::npos) << s;
    s.replace(at, s.find(',', at) - at, "\"steps\": 1");
    std::ofstream(c / "summary.json", std::ios::binary | std::ios::trunc) << s;
  }
  ccsim::render::Image snap = ccsim::render::readPng((c / "snapshots" / "frame_000005.png").string());
  for (int y = 100; y < 110; ++y)
    for (int x = 200; x < 210; ++x) snap.rgba[(static_cast<std::size_t>(y) * 320 + x) * 4] ^= 0x80;
  ccsim::render::writePng((c / "snapshots" / "frame_000005.png").string(), snap);
  const fs::path diffs = dir.path() / "diffs";
  const auto changed = runCcsim("compare " + q(a) + " " + q(c) + " --diff-dir " + q(diffs) + " --report " +
                                q(dir.path() / "changed.json"));
  EXPECT_EQ(changed.exit_code, 1) << changed.err;
  EXPECT_TRUE(hasLineStartingWith(changed.err, "FAIL telemetry.csv (33 columns, 150 rows; 1 of 33 columns outside "
                                               "tolerance: q2_deg |Δ| "))
      << changed.err;
  EXPECT_NE(changed.err.find("q2_deg |Δ| "), std::string::npos);
  EXPECT_NE(changed.err.find(" at t = 0.99 s (allowed "), std::string::npos) << changed.err;
  EXPECT_NE(changed.err.find("timing.steps REF 15000, NEW 1"), std::string::npos) << changed.err;
  EXPECT_TRUE(hasLineStartingWith(changed.err, "FAIL snapshots/frame_000005.png (320x240, 100 pixels over 12 "
                                               "(0.13 %, allowed 0.01 %)"))
      << changed.err;
  EXPECT_NE(changed.err.find("box x 200..209, y 100..109"), std::string::npos) << changed.err;
  EXPECT_TRUE(hasLineStartingWith(changed.err, "PASS video.mp4 (byte-identical)")) << changed.err;
  EXPECT_TRUE(fs::exists(diffs / "snapshots" / "frame_000005.diff.png"));
  EXPECT_TRUE(fs::exists(diffs / "snapshots" / "frame_000005.actual.png"));
  EXPECT_TRUE(fs::exists(diffs / "snapshots" / "frame_000005.expected.png"));
  EXPECT_EQ(python("import json,sys; r=json.load(open(sys.argv[1])); assert r[\"exit_code\"]==1; "
                   "bad=sorted(f[\"file\"] for f in r[\"files\"] if f[\"verdict\"]==\"fail\"); "
                   "assert bad==[\"snapshots/frame_000005.png\",\"summary.json\",\"telemetry.csv\"], bad",
                   dir.path() / "changed.json"),
            0);

  // The same change passes with a tolerance file that allows it (per column) and ignores the rest.
  const fs::path tol = dir.write("tol.yaml", "telemetry:\n  columns: {q2_deg: {abs: 100}}\nsummary:\n  ignore: "
                                             "[timing.steps]\nignore: [snapshots/*]\n");
  const auto allowed = runCcsim("compare " + q(a) + " " + q(c) + " --tolerances " + q(tol));
  EXPECT_EQ(allowed.exit_code, 0) << allowed.err;
  EXPECT_TRUE(hasLineStartingWith(allowed.err, "SKIP snapshots/frame_000005.png (ignored by the tolerance file)"))
      << allowed.err;
}

TEST(CompareCli, ABadToleranceFileExitsThreeWithFileLineCol) {
  TempDir dir;
  const fs::path a = fakeRun(dir, "a");
  const fs::path tol = dir.write("tol.yaml", "telemetry:\n  default: {abs: 1e-3, rell: 1}\n");
  const auto r = runCcsim("compare " + q(a) + " " + q(a) + " --tolerances " + q(tol));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find(tol.string() + ":2:24: telemetry.default.rell: unknown key (did you mean 'rel'?)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("ccsim: bad tolerance file " + tol.string() + " (1 problem)"), std::string::npos) << r.err;
  EXPECT_EQ(runCcsim("compare " + q(a) + " " + q(a) + " --tolerances " + q(dir.path() / "none.yaml")).exit_code, 3);
}

TEST(CompareCli, MissingOrForeignRunDirectoriesExitThree) {
  TempDir dir;
  const fs::path a = fakeRun(dir, "a");
  auto r = runCcsim("compare " + q(a) + " " + q(dir.path() / "missing"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("NEW " + (dir.path() / "missing").string() + ": not a run directory: no such file"),
            std::string::npos)
      << r.err;
  dir.write("other/notes.txt", "x");
  r = runCcsim("compare " + q(dir.path() / "other") + " " + q(a));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("not a ccsim run directory: scenario.yaml is"), std::string::npos) << r.err;
  // A run whose telemetry cannot be read: its line says ERROR and where.
  const fs::path bad = fakeRun(dir, "bad", "t_s,q1_deg\n0,one\n");
  r = runCcsim("compare " + q(a) + " " + q(bad) + " --report " + q(dir.path() / "r.xml"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("ERROR telemetry.csv (" + (bad / "telemetry.csv").string() + ":2:3:"), std::string::npos)
      << r.err;
  EXPECT_NE(ccsim::test::readFile(dir.path() / "r.xml").find("<error type=\"unreadable\""), std::string::npos);
}

TEST(CompareCli, BadCommandLinesExitTwoAndUnwritableReportsFour) {
  TempDir dir;
  const fs::path a = fakeRun(dir, "a");
  EXPECT_EQ(runCcsim("compare").exit_code, 2);
  EXPECT_EQ(runCcsim("compare " + q(a)).exit_code, 2);
  EXPECT_EQ(runCcsim("compare " + q(a) + " " + q(a) + " " + q(a)).exit_code, 2);
  const auto unknown = runCcsim("compare " + q(a) + " " + q(a) + " --bogus");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown option '--bogus'"), std::string::npos);
  const auto format = runCcsim("compare " + q(a) + " " + q(a) + " --report r.txt");
  EXPECT_EQ(format.exit_code, 2);
  EXPECT_NE(format.err.find("must end in .json (JSON) or .xml (JUnit XML)"), std::string::npos) << format.err;
  EXPECT_EQ(runCcsim("compare " + q(a) + " " + q(a) + " --tolerances").exit_code, 2);
  EXPECT_EQ(runCcsim("imgdiff a.png").exit_code, 2);
  EXPECT_EQ(runCcsim("imgdiff a.png b.png --threshold 300").exit_code, 2);
  EXPECT_EQ(runCcsim("imgdiff a.png b.png --max-fraction x").exit_code, 2);
  for (const char* help : {"compare --help", "imgdiff --help"}) {
    const auto h = runCcsim(help);
    EXPECT_EQ(h.exit_code, 0);
    EXPECT_NE(h.out.find("usage: ccsim"), std::string::npos) << help;
  }
  const auto unwritable = runCcsim("compare " + q(a) + " " + q(a) + " --report " + q(dir.path() / "no/such/r.json"));
  EXPECT_EQ(unwritable.exit_code, 4) << unwritable.err;
  EXPECT_NE(unwritable.err.find("cannot write the report"), std::string::npos) << unwritable.err;
}

// A tolerance file that is a directory was read as an empty file (the defaults), and a FIFO blocked forever: both are
// named for what they are, exit 3.
TEST(CompareCli, ATolerancePathThatIsNoRegularFileIsNamed) {
  TempDir dir;
  const fs::path a = fakeRun(dir, "a");
  const fs::path fifo = dir.path() / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const auto& [path, what] : {std::pair{dir.path(), "a directory"}, std::pair{fifo, "a FIFO"}}) {
    const auto r = runCcsim("compare " + q(a) + " " + q(a) + " --tolerances " + q(path));
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_NE(r.err.find(std::string("it is ") + what), std::string::npos) << r.err;
  }
}

// A telemetry.csv of NUL bytes (a sparse file) was reported FAIL "0 columns" (exit 1) after gigabytes of memory, and
// a 1 GiB one took 5 GB: one holding a NUL byte is unreadable (exit 3) as soon as it is seen, and one over the 1 GiB
// bound is refused from its size (the file is sparse here: nothing is written to the disk).
TEST(CompareCli, ATelemetryOfNulBytesOrOverTheBoundIsUnreadable) {
  TempDir dir;
  const fs::path a = fakeRun(dir, "a"), nul = fakeRun(dir, "nul"), big = fakeRun(dir, "big");
  fs::resize_file(nul / "telemetry.csv", 1 << 20);
  fs::resize_file(big / "telemetry.csv", (std::uintmax_t{1} << 30) + 1);
  const auto r1 = runCcsim("compare " + q(a) + " " + q(nul));
  EXPECT_EQ(r1.exit_code, 3) << r1.err;
  EXPECT_NE(r1.err.find("holds NUL bytes"), std::string::npos) << r1.err;
  const auto r2 = runCcsim("compare " + q(a) + " " + q(big));
  EXPECT_EQ(r2.exit_code, 3) << r2.err;
  EXPECT_NE(r2.err.find("more than the 1 GiB"), std::string::npos) << r2.err;
}

// Reports and diff images are never written into, or over, an input: --report REF/summary.json and --diff-dir REF
// (or a directory inside NEW, or one holding REF) exit 4 and leave the runs as they were.
TEST(CompareCli, ReportsAndDiffImagesNeverGoIntoAnInput) {
  TempDir dir;
  const fs::path a = fakeRun(dir, "a"), b = fakeRun(dir, "b");
  const std::string summary = ccsim::test::readFile(a / "summary.json");
  for (const std::string& opt : {"--report " + q(a / "summary.json"), "--report " + q(b / "r.json"),
                                 "--diff-dir " + q(a), "--diff-dir " + q(b / "diffs"), "--diff-dir " + q(dir.path())}) {
    const auto r = runCcsim("compare " + q(a) + " " + q(b) + " " + opt);
    EXPECT_EQ(r.exit_code, 4) << opt << r.err;
    EXPECT_NE(r.err.find("input"), std::string::npos) << r.err;
  }
  EXPECT_EQ(ccsim::test::readFile(a / "summary.json"), summary);
  EXPECT_FALSE(fs::exists(b / "r.json"));
  EXPECT_FALSE(fs::exists(b / "diffs"));
  EXPECT_EQ(runCcsim("compare " + q(a) + " " + q(b) + " --report " + q(dir.path() / "r.json")).exit_code, 0);
}

namespace {
std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xffffffffu;
  for (const unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}
std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}
std::string chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}
}  // namespace

// A 71-byte PNG (and a sibling of another declared size) whose header declares 30000 x 30000 pixels (3.6 GB decoded) is refused from its header, at once, as
// an unreadable input (exit 3), instead of being decoded.
TEST(Imgdiff, APngDeclaringMorePixelsThanTheLimitIsRefusedFromItsHeader) {
  TempDir dir;
  const std::string ihdr = be32(30000) + be32(30000) + std::string("\x08\x06\x00\x00\x00", 5);
  const std::string idat = chunk("IDAT", std::string("\x78\x9c", 2));
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + idat + chunk("IEND", "");
  const auto bomb = dir.write("bomb.png", png);
  const std::string ihdr2 = be32(30000) + be32(29999) + std::string("\x08\x06\x00\x00\x00", 5);
  const auto other = dir.write("other.png", std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr2) + idat + chunk("IEND", ""));
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = runCcsim("imgdiff " + q(bomb) + " " + q(other));  // byte-identical files pass unread
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("declares 30000 x 30000 pixels"), std::string::npos) << r.err;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

namespace {
// `image` as a 16-bit RGBA PNG (each 8-bit sample v stored as v * 257, exactly the same value), written with libpng.
void write16BitPng(const fs::path& path, const ccsim::render::Image& image) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 16,
               PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  std::vector<std::uint8_t> row(static_cast<std::size_t>(image.width) * 8);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width * 4; ++x) {
      const unsigned v = image.rgba[static_cast<std::size_t>(y * image.width * 4 + x)] * 257u;
      row[static_cast<std::size_t>(2 * x)] = static_cast<std::uint8_t>(v >> 8);  // big-endian, as PNG stores it
      row[static_cast<std::size_t>(2 * x + 1)] = static_cast<std::uint8_t>(v & 0xff);
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}
// An opaque w x h image whose colour channels are (i * mul) % mod, i the byte index: a pattern for the readers.
ccsim::render::Image pattern(int w, int h, std::size_t mul, std::size_t mod) {
  ccsim::render::Image a;
  a.width = w;
  a.height = h;
  a.rgba.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4u, 255);
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    if (i % 4 != 3) a.rgba[i] = static_cast<std::uint8_t>((i * mul) % mod);
  return a;
}

}  // namespace

// A 16-bit copy of an image (the same pixels) is the same image: its samples are read as stored and scaled to 8 bits
// (a read that takes them for linear light finds 98.9 % of the pixels different).
TEST(Imgdiff, ASixteenBitCopyOfAnImageIsTheSameImage) {
  TempDir dir;
  const ccsim::render::Image a = pattern(64, 32, 37, 256);
  const fs::path p8 = dir.path() / "image.png", p16 = dir.path() / "image16.png";
  ccsim::render::writePng(p8.string(), a);
  ASSERT_NO_FATAL_FAILURE(write16BitPng(p16, a));
  const ccsim::render::Image b = ccsim::render::readPng(p16.string());
  EXPECT_EQ(b.width, 64);
  EXPECT_TRUE(b.rgba == a.rgba);
  const auto r = runCcsim("imgdiff " + q(p8) + " " + q(p16));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("pixel-identical"), std::string::npos) << r.err;
}

TEST(Imgdiff, OnePixelIsWithinTheGoldenMetricAndABlockFailsWithDiffImages) {
  TempDir dir;
  ccsim::render::Image a;
  a.width = 200;
  a.height = 100;
  a.rgba.assign(200u * 100u * 4u, 255);
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    if (i % 4 != 3) a.rgba[i] = static_cast<std::uint8_t>((i / 4) % 200);
  ccsim::render::Image b = a;
  b.rgba[(50 * 200 + 60) * 4] ^= 0xff;  // one pixel of 20000: 5e-5 of them, under 1e-4
  const fs::path pa = dir.path() / "expected.png", pb = dir.path() / "actual.png", pc = dir.path() / "block.png";
  ccsim::render::writePng(pa.string(), a);
  ccsim::render::writePng(pb.string(), b);
  auto r = runCcsim("imgdiff " + q(pa) + " " + q(pb));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(hasLineStartingWith(r.err, "PASS actual.png (200x100, 1 pixel over 12 (0.005 %, allowed 0.01 %)")) << r.err;
  EXPECT_EQ(runCcsim("imgdiff " + q(pa) + " " + q(pb) + " --max-fraction 0").exit_code, 1);
  for (int y = 10; y < 13; ++y)
    for (int x = 10; x < 13; ++x) b.rgba[(static_cast<std::size_t>(y) * 200 + x) * 4 + 1] ^= 0xff;
  ccsim::render::writePng(pc.string(), b);
  r = runCcsim("imgdiff " + q(pa) + " " + q(pc) + " --diff-dir " + q(dir.path() / "d"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(hasLineStartingWith(r.err, "FAIL block.png (200x100, 10 pixels over 12 (0.05 %, allowed 0.01 %)")) << r.err;
  EXPECT_NE(r.err.find("box x 10..60, y 10..50"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir.path() / "d" / "block.diff.png"));
  EXPECT_EQ(runCcsim("imgdiff " + q(pa) + " " + q(pc) + " --max-fraction 1e-3").exit_code, 0);
  EXPECT_EQ(runCcsim("imgdiff " + q(pa) + " " + q(dir.path() / "none.png")).exit_code, 3);
  const fs::path junk = dir.write("junk.png", "not a png");
  EXPECT_EQ(runCcsim("imgdiff " + q(pa) + " " + q(junk)).exit_code, 3);
}

// A diff image that cannot be written (a full disk: here a 512-byte file size limit, SIGXFSZ ignored so the write
// fails with EFBIG) is an output error, exit 4, and leaves no diff directory behind, empty or half filled.
TEST(Imgdiff, AFailedDiffWriteLeavesNoDiffDirectory) {
  TempDir dir;
  const ccsim::render::Image a = pattern(200, 100, 7919, 251);  // noise: no PNG of it fits 512 bytes
  ccsim::render::Image b = a;
  for (std::size_t i = 0; i < b.rgba.size() / 2; i += 4) b.rgba[i] ^= 0xff;
  const fs::path pa = dir.path() / "expected.png", pb = dir.path() / "actual.png";
  ccsim::render::writePng(pa.string(), a);
  ccsim::render::writePng(pb.string(), b);
  const fs::path diffs = dir.path() / "diffs" / "nested";
  const auto r = runCcsim("imgdiff " + q(pa) + " " + q(pb) + " --diff-dir " + q(diffs), "trap '' XFSZ; ulimit -f 1;");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "diffs")) << r.err;
  // Without the limit the same command writes the three images.
  EXPECT_EQ(runCcsim("imgdiff " + q(pa) + " " + q(pb) + " --diff-dir " + q(diffs)).exit_code, 1);
  EXPECT_TRUE(fs::exists(diffs / "actual.diff.png"));
}

// docs/architecture.md: ccsim maps neither libpng nor FFmpeg (nor OSMesa); compare loads them from its module.
TEST(CompareCli, TheExecutableLinksNoImageOrVideoLibrary) {
  TempDir dir;
  const auto out = dir.path() / "ldd.txt";
  ASSERT_EQ(std::system(("ldd '" + std::string(CCSIM_EXE) + "' > " + q(out)).c_str()), 0);
  const std::string ldd = ccsim::test::readFile(out);
  for (const char* lib : {"libpng", "libavcodec", "libavformat", "libswscale", "libOSMesa", "libassimp"})
    EXPECT_EQ(ldd.find(lib), std::string::npos) << lib << " in\n" << ldd;
}
