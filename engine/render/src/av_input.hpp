#pragma once
// What reading a video shares (video_reader.cpp) and what the encoder reports with (video_writer.cpp): FFmpeg's
// error text, and an input file opened at its best video stream.
extern "C" {
#include <libavformat/avformat.h>
#include <libavutil/error.h>
}

#include <string>

#include "ccsim/render/image_io.hpp"

namespace ccsim::render {

inline std::string avError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

// A demuxer on `path` with its stream info read, and the index of its best video stream; closed when destroyed.
// Throws OutputError naming the path.
struct VideoInput {
  AVFormatContext* format = nullptr;
  int stream = -1;
  explicit VideoInput(const std::string& path) {
    int rc = avformat_open_input(&format, path.c_str(), nullptr, nullptr);
    if (rc < 0) throw OutputError("cannot open video " + path + ": " + avError(rc));
    if ((rc = avformat_find_stream_info(format, nullptr)) < 0) {
      avformat_close_input(&format);
      throw OutputError("cannot read the stream info of " + path + ": " + avError(rc));
    }
    stream = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (stream < 0) {
      avformat_close_input(&format);
      throw OutputError("no video stream in " + path);
    }
  }
  ~VideoInput() { avformat_close_input(&format); }
  VideoInput(const VideoInput&) = delete;
  VideoInput& operator=(const VideoInput&) = delete;
  const AVStream* videoStream() const { return format->streams[stream]; }
};

}  // namespace ccsim::render
