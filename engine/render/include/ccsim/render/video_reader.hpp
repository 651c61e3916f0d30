#pragma once
// Decoding a video's frames to RGBA, in presentation order, as ccsim encodes them (BT.709 coefficients, the stream's
// range to full-range RGB): the one FFmpeg decoder, for `ccsim compare`'s media module and the tests' first-frame
// checks (image_io.hpp's decodeFirstFrame).
#include <memory>
#include <string>

#include "ccsim/render/scene.hpp"

namespace ccsim::render {

struct VideoStreamInfo {
  int width = 0, height = 0;
  double fps = 0;  // the stream's average frame rate (0 if unknown)
  std::string codec;
};

class VideoReader {
 public:
  explicit VideoReader(const std::string& path);  // throws OutputError naming the path
  ~VideoReader();
  VideoReader(const VideoReader&) = delete;
  VideoReader& operator=(const VideoReader&) = delete;

  const VideoStreamInfo& info() const;
  // The next frame into `frame`; false at the end of the stream. Throws OutputError for a corrupt stream.
  bool next(Image& frame);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ccsim::render
