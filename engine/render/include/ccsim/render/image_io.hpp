#pragma once
// PNG writing and H.264/MP4 encoding. Both write to a temporary name and rename into place when complete.
#include <memory>
#include <stdexcept>
#include <string>

#include "ccsim/render/scene.hpp"

namespace ccsim::render {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes an RGBA PNG (zlib level from 0..9, default fast). Throws OutputError naming the path.
void writePng(const std::string& path, const Image& image, int zlib_level = 1);
// Reads an RGBA8 PNG (any PNG is converted to RGBA8). Throws OutputError naming the path.
Image readPng(const std::string& path);

struct VideoConfig {
  int width = 640;             // even, > 0 (yuv420p)
  int height = 360;            // even, > 0
  int fps = 30;                // > 0, integer frame rate
  int crf = 20;                // libx264 constant rate factor 0..51
  std::string preset = "veryfast";
  int threads = 1;             // encoder threads: output is bit-identical for a fixed count
};

// Streams frames to libx264 in an MP4. The file appears at `path` only after finish() succeeds;
// until then it is written to `path + ".partial"`; a VideoWriter destroyed without finish() removes it.
class VideoWriter {
 public:
  VideoWriter(const std::string& path, const VideoConfig& config);  // throws OutputError
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void addFrame(const Image& frame);  // image size must equal the config's; throws OutputError
  void finish();                      // flushes, writes the trailer, renames into place
  long framesWritten() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// What libavformat reads back from a video file (used by tests and `ccsim inspect`).
struct VideoProbe {
  std::string codec;       // e.g. "h264"
  int width = 0;
  int height = 0;
  long frames = 0;         // counted by demuxing every packet
  double duration_s = 0;   // from the container
  double fps = 0;
  std::string color_primaries;  // e.g. "bt709"
};
VideoProbe probeVideo(const std::string& path);  // throws OutputError
// Decodes the first video frame to RGBA (for PSNR checks against a PNG).
Image decodeFirstFrame(const std::string& path);  // throws OutputError

}  // namespace ccsim::render
