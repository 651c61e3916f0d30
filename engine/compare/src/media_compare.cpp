#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <future>
#include <sstream>

#include "ccsim/compare/media.hpp"

namespace ccsim::compare {
namespace fs = std::filesystem;
namespace {

// Whole-file equality, so that byte-identical outputs (the usual case) never need decoding.
bool sameBytes(const std::string& a, const std::string& b) {
  std::error_code ec1, ec2;
  const auto sa = fs::file_size(a, ec1), sb = fs::file_size(b, ec2);
  if (ec1 || ec2 || sa != sb) return false;
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  if (!fa || !fb) return false;
  std::vector<char> ba(1 << 16), bb(1 << 16);
  while (fa && fb) {
    fa.read(ba.data(), static_cast<std::streamsize>(ba.size()));
    fb.read(bb.data(), static_cast<std::streamsize>(bb.size()));
    if (fa.gcount() != fb.gcount()) return false;
    if (!std::equal(ba.begin(), ba.begin() + fa.gcount(), bb.begin())) return false;
  }
  return fa.eof() && fb.eof();
}

std::string size(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

std::string percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g %%", 100.0 * fraction);
  return buf;
}

std::string plural(long n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

// "3 pixels over 12 (0.0039 %, allowed 0.01 %), PSNR 51.2 dB, largest difference 40, box x 10..12, y 4..4"
std::string summary(const ImageDiff& d, const ImageTolerance& t) {
  if (d.identical) return "pixel-identical";
  std::string s = std::to_string(d.pixels_over) + (d.pixels_over == 1 ? " pixel" : " pixels") + " over " +
                  std::to_string(t.threshold) + " (" + percent(d.fraction_over) + ", allowed " +
                  percent(t.max_fraction) + "), PSNR " + fmtNumber(d.psnr_db) + " dB";
  if (t.min_psnr_db > 0) s += " (required " + fmtNumber(t.min_psnr_db) + " dB)";
  return s + ", largest difference " + std::to_string(d.max_channel_diff) + ", box x " + std::to_string(d.min_x) +
         ".." + std::to_string(d.max_x) + ", y " + std::to_string(d.min_y) + ".." + std::to_string(d.max_y);
}

Json diffJson(const ImageDiff& d) {
  Json j = Json::object();
  j.set("width", d.width).set("height", d.height).set("identical", d.identical).set("pixels_over", d.pixels_over)
      .set("fraction_over", d.fraction_over).set("psnr_db", d.identical ? Json() : Json(d.psnr_db))
      .set("max_channel_diff", d.max_channel_diff);
  if (!d.identical)
    j.set("box", Json::object().set("min_x", d.min_x).set("min_y", d.min_y).set("max_x", d.max_x).set("max_y", d.max_y));
  return j;
}

Json toleranceJson(const ImageTolerance& t) {
  return Json::object().set("threshold", t.threshold).set("max_fraction", t.max_fraction)
      .set("min_psnr_db", t.min_psnr_db);
}

// Writes DIR/<stem>.{actual,expected,diff}.png; returns the diff's path. Throws WriteError.
Json writeDiffs(const DiffOutput& out, const std::string& stem, const Image& actual, const Image& expected) {
  const fs::path base = out.dir / stem;
  // The directories this call makes (innermost last) and the files it writes: a failed write (a full disk) takes them
  // away again, so that no empty diff directory or lone half of a diff set is left.
  std::vector<fs::path> made;
  for (fs::path d = base.parent_path(); !d.empty() && !fs::exists(fs::symlink_status(d)); d = d.parent_path())
    made.insert(made.begin(), d);
  std::error_code ec;
  fs::create_directories(base.parent_path(), ec);
  if (ec) throw WriteError("cannot create " + base.parent_path().string() + ": " + ec.message());
  const std::string a = base.string() + ".actual.png", e = base.string() + ".expected.png",
                    d = base.string() + ".diff.png";
  std::vector<std::string> written;
  try {
    const MediaBackend& media = mediaBackend();
    media.writePng(a, actual);
    written.push_back(a);
    media.writePng(e, expected);
    written.push_back(e);
    media.writePng(d, diffImage(actual, expected));
  } catch (const std::exception& x) {
    for (const auto& f : written) fs::remove(f, ec);
    for (auto it = made.rbegin(); it != made.rend(); ++it) fs::remove(*it, ec);  // only if empty
    throw WriteError(x.what());
  }
  return Json::object().set("actual", a).set("expected", e).set("diff", d);
}

std::string stemOf(const std::string& file) {
  const fs::path p(file);
  return (p.parent_path() / p.stem()).string();
}

FileResult start(const std::string& file, const char* kind, const ImageTolerance& t) {
  FileResult r;
  r.file = file;
  r.kind = kind;
  r.data.set("tolerance", toleranceJson(t));
  return r;
}

FileResult error(FileResult r, const std::string& what) {
  r.verdict = Verdict::Error;
  r.message = what;
  r.details.push_back(what);
  return r;
}

}  // namespace

FileResult compareImageFiles(const std::string& expected_path, const std::string& actual_path, const std::string& file,
                             const ImageTolerance& t, const DiffOutput& diffs) {
  FileResult r = start(file, "image", t);
  if (sameBytes(expected_path, actual_path)) {
    r.message = "byte-identical";
    r.data.set("identical", true);
    return r;
  }
  Image expected, actual;
  try {
    const MediaBackend& media = mediaBackend();
    expected = media.readPng(expected_path);
    actual = media.readPng(actual_path);
  } catch (const std::exception& e) {
    return error(std::move(r), e.what());
  }
  const ImageDiff d = compareImages(actual, expected, t.threshold);
  if (!d.same_size) {
    r.verdict = Verdict::Fail;
    r.message = "sizes differ: REF " + size(expected.width, expected.height) + ", NEW " + size(actual.width, actual.height);
    r.details.push_back(r.message);
    return r;
  }
  r.data.set("diff", diffJson(d));
  r.verdict = withinTolerance(d, t) ? Verdict::Pass : Verdict::Fail;
  r.message = size(d.width, d.height) + ", " + summary(d, t);
  if (r.verdict == Verdict::Fail) {
    r.details.push_back(r.message);
    if (!diffs.dir.empty()) {
      Json written = writeDiffs(diffs, stemOf(file), actual, expected);
      r.message += "; diff " + written.find("diff")->asString();
      r.data.set("diff_images", std::move(written));
    }
  }
  return r;
}

namespace {

// Both videos decoded frame by frame and compared: the frame counts, the frames outside the tolerance (the first
// 1000 as JSON), the first and the worst of them (their images kept for the diff files) and the worst of all.
struct FrameScan {
  long frames_ref = 0, frames_new = 0, first_bad = -1, worst_k = -1, worst_any_k = -1;
  ImageDiff worst, worst_any;
  std::vector<long> bad;
  Json failing = Json::array();
  Image first_a, first_b, worst_a, worst_b;
};

FrameScan scanFrames(VideoFrames& ref, VideoFrames& actual, const ImageTolerance& t, bool keep_images) {
  FrameScan sc;
  Image a, b;
  for (long k = 0;; ++k) {
    // The two decoders are independent: REF's frame decodes on a second thread while NEW's decodes here (decoding
    // is bit-exact, so this changes no result; it halves the wall time on two cores).
    std::future<bool> next_ref = std::async(std::launch::async, [&] { return ref.next(b); });
    bool got_new = false;
    try {
      got_new = actual.next(a);
    } catch (...) {
      next_ref.wait();
      throw;
    }
    const bool got_ref = next_ref.get();
    sc.frames_ref += got_ref ? 1 : 0;
    sc.frames_new += got_new ? 1 : 0;
    if (!got_ref || !got_new) {  // one has ended: count what is left of the other
      while (got_ref && ref.next(b)) ++sc.frames_ref;
      while (got_new && actual.next(a)) ++sc.frames_new;
      return sc;
    }
    const ImageDiff d = compareImages(a, b, t.threshold);
    if (!d.identical && (sc.worst_any_k < 0 || d.fraction_over > sc.worst_any.fraction_over ||
                         (d.fraction_over == sc.worst_any.fraction_over && d.psnr_db < sc.worst_any.psnr_db))) {
      sc.worst_any = d;
      sc.worst_any_k = k;
    }
    if (withinTolerance(d, t)) continue;
    sc.bad.push_back(k);
    if (sc.failing.items().size() < 1000) sc.failing.push(diffJson(d).set("frame", k));
    if (sc.first_bad < 0) {
      sc.first_bad = k;
      if (keep_images) {
        sc.first_a = a;
        sc.first_b = b;
      }
    }
    if (sc.worst_k < 0 || d.fraction_over > sc.worst.fraction_over) {
      sc.worst = d;
      sc.worst_k = k;
      if (keep_images) {
        sc.worst_a = a;
        sc.worst_b = b;
      }
    }
  }
}

// The diff images of the first and the worst failing frame, as FILE.frame_NNNNNN.*.
Json writeFrameDiffs(const DiffOutput& diffs, const std::string& file, const FrameScan& sc) {
  const std::string stem = stemOf(file);
  Json written = Json::object();
  char name[32];
  std::snprintf(name, sizeof name, ".frame_%06ld", sc.first_bad);
  written.set("first", writeDiffs(diffs, stem + name, sc.first_a, sc.first_b));
  if (sc.worst_k != sc.first_bad) {
    std::snprintf(name, sizeof name, ".frame_%06ld", sc.worst_k);
    written.set("worst", writeDiffs(diffs, stem + name, sc.worst_a, sc.worst_b));
  }
  return written;
}

}  // namespace

FileResult compareVideoFiles(const std::string& expected_path, const std::string& actual_path, const std::string& file,
                             const ImageTolerance& t, const DiffOutput& diffs) {
  FileResult r = start(file, "video", t);
  if (sameBytes(expected_path, actual_path)) {
    r.message = "byte-identical";
    r.data.set("identical", true);
    return r;
  }
  std::unique_ptr<VideoFrames> ref, actual;
  try {
    const MediaBackend& media = mediaBackend();
    ref = media.openVideo(expected_path);
    actual = media.openVideo(actual_path);
  } catch (const std::exception& e) {
    return error(std::move(r), e.what());
  }
  const VideoInfo& ri = ref->info();
  const VideoInfo& ni = actual->info();
  r.data.set("width", ri.width).set("height", ri.height).set("fps", ri.fps).set("codec", ri.codec);
  if (ri.width != ni.width || ri.height != ni.height) {
    r.verdict = Verdict::Fail;
    r.message = "sizes differ: REF " + size(ri.width, ri.height) + ", NEW " + size(ni.width, ni.height);
    r.details.push_back(r.message);
    return r;
  }
  auto when = [&](long k) {
    return "frame " + std::to_string(k) +
           (ri.fps > 0 ? " (t = " + fmtNumber(static_cast<double>(k) / ri.fps) + " s)" : std::string());
  };
  FrameScan sc;
  try {
    sc = scanFrames(*ref, *actual, t, !diffs.dir.empty());
  } catch (const std::exception& e) {
    return error(std::move(r), e.what());
  }
  r.data.set("frames_ref", sc.frames_ref).set("frames_new", sc.frames_new)
      .set("frames_outside", static_cast<long>(sc.bad.size())).set("failing_frames", std::move(sc.failing));
  std::string head = plural(sc.frames_ref, "frame", "frames") + " " + size(ri.width, ri.height);
  std::vector<std::string> problems;
  if (sc.frames_ref != sc.frames_new) {
    problems.push_back("REF has " + std::to_string(sc.frames_ref) + " frames, NEW " + std::to_string(sc.frames_new));
    r.details.push_back("frame counts differ: REF " + std::to_string(sc.frames_ref) + ", NEW " +
                        std::to_string(sc.frames_new));
  }
  if (!sc.bad.empty()) {
    std::string list;
    for (std::size_t i = 0; i < sc.bad.size() && i < 8; ++i) list += (i == 0 ? "" : ", ") + std::to_string(sc.bad[i]);
    if (sc.bad.size() > 8) list += ", ...";
    problems.push_back(plural(static_cast<long>(sc.bad.size()), "frame", "frames") + " outside tolerance (" + list +
                       "), the first " + when(sc.first_bad) + "; worst " + when(sc.worst_k) + ": " +
                       summary(sc.worst, t));
    r.details.push_back("frames outside tolerance: " + list);
    r.data.set("first_failing_frame", sc.first_bad).set("worst_frame", sc.worst_k).set("worst", diffJson(sc.worst));
    if (!diffs.dir.empty()) {
      Json written = writeFrameDiffs(diffs, file, sc);
      problems.back() += "; diff " + written.find("first")->find("diff")->asString();
      r.data.set("diff_images", std::move(written));
    }
  }
  if (problems.empty()) {
    r.verdict = Verdict::Pass;
    r.message = head + (sc.worst_any_k < 0 ? ", pixel-identical"
                                           : "; worst " + when(sc.worst_any_k) + ": " + summary(sc.worst_any, t));
  } else {
    r.verdict = Verdict::Fail;
    r.message = head;
    for (const auto& p : problems) r.message += "; " + p;
  }
  return r;
}

}  // namespace ccsim::compare
