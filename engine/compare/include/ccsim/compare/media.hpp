#pragma once
// Images and videos of two runs. Decoding (PNG with libpng, H.264/MP4 with libavformat/libavcodec/libswscale) is
// done by the ccsim_compare_media module, loaded with dlopen the first time an image is read, so that ccsim itself
// never maps those libraries (docs/architecture.md); the metric and the verdicts are image_metric.hpp's.
#include <filesystem>
#include <memory>
#include <string>

#include "ccsim/compare/image_metric.hpp"
#include "ccsim/compare/result.hpp"
#include "ccsim/render/video_reader.hpp"

namespace ccsim::compare {

using VideoInfo = render::VideoStreamInfo;  // size, the stream's average frame rate (0 if unknown), codec

// Frames of one video, in presentation order, decoded to RGBA (BT.709, as ccsim encodes them).
class VideoFrames {
 public:
  virtual ~VideoFrames() = default;
  virtual const VideoInfo& info() const = 0;
  // The next frame into `frame`; false at the end. Throws std::runtime_error for a corrupt stream.
  virtual bool next(Image& frame) = 0;
};

// What the module provides. Every function throws std::runtime_error naming the path when it cannot.
class MediaBackend {
 public:
  virtual ~MediaBackend() = default;
  virtual Image readPng(const std::string& path) const = 0;
  virtual void writePng(const std::string& path, const Image& image) const = 0;  // temp name, then renamed
  virtual std::unique_ptr<VideoFrames> openVideo(const std::string& path) const = 0;
};

// The module's backend, loaded on first use and kept for the process. Throws std::runtime_error if it cannot be.
const MediaBackend& mediaBackend();

// Where failing images go (--diff-dir): DIR/<path in the run without .png>.{actual,expected,diff}.png, the diff
// being |actual − expected| × 4. Empty: nothing is written.
struct DiffOutput {
  std::filesystem::path dir;
};

// An image file (NEW `actual` against REF `expected`), named `file` in the reports.
FileResult compareImageFiles(const std::string& expected_path, const std::string& actual_path,
                             const std::string& file, const ImageTolerance& tolerance, const DiffOutput& diffs);
// Two videos frame by frame with the image metric: the frame counts and sizes must match, every frame must be
// within `tolerance`. The reports name the failing frames (0-based k, at t = k / fps) and the worst one; diff images
// are written for the first failing frame and the worst one.
FileResult compareVideoFiles(const std::string& expected_path, const std::string& actual_path,
                             const std::string& file, const ImageTolerance& tolerance, const DiffOutput& diffs);

}  // namespace ccsim::compare
