// The ccsim_compare_media module: PNG and video decoding for `ccsim compare` and `ccsim imgdiff`, loaded with dlopen
// by media_loader.cpp so that the ccsim executable does not link libpng or FFmpeg. Only std::runtime_error leaves it.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libswscale/swscale.h>
}

#include <stdexcept>

#include "ccsim/compare/media.hpp"
#include "ccsim/render/image_io.hpp"

namespace ccsim::compare {
namespace {

std::string avError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

class AvVideoFrames final : public VideoFrames {
 public:
  explicit AvVideoFrames(const std::string& path) : path_(path) {
    av_log_set_level(AV_LOG_ERROR);
    int rc = avformat_open_input(&format_, path.c_str(), nullptr, nullptr);
    if (rc < 0) fail("cannot open", rc);
    if ((rc = avformat_find_stream_info(format_, nullptr)) < 0) fail("cannot read the stream info of", rc);
    stream_ = av_find_best_stream(format_, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (stream_ < 0) throw std::runtime_error("no video stream in " + path);
    const AVStream* s = format_->streams[stream_];
    const AVCodec* decoder = avcodec_find_decoder(s->codecpar->codec_id);
    if (decoder == nullptr) throw std::runtime_error("no decoder for the video stream of " + path);
    codec_ = avcodec_alloc_context3(decoder);
    packet_ = av_packet_alloc();
    frame_ = av_frame_alloc();
    if (codec_ == nullptr || packet_ == nullptr || frame_ == nullptr)
      throw std::runtime_error("out of memory decoding " + path);
    if ((rc = avcodec_parameters_to_context(codec_, s->codecpar)) < 0) fail("bad codec parameters in", rc);
    codec_->thread_count = 1;  // decoding is bit-exact at any thread count; one keeps memory flat
    if ((rc = avcodec_open2(codec_, decoder, nullptr)) < 0) fail("cannot open the decoder for", rc);
    info_.width = s->codecpar->width;
    info_.height = s->codecpar->height;
    info_.codec = avcodec_get_name(s->codecpar->codec_id);
    const AVRational rate = s->avg_frame_rate.num > 0 ? s->avg_frame_rate : s->r_frame_rate;
    info_.fps = rate.den != 0 && rate.num > 0 ? av_q2d(rate) : 0.0;
  }

  ~AvVideoFrames() override {
    sws_freeContext(sws_);
    av_frame_free(&frame_);
    av_packet_free(&packet_);
    avcodec_free_context(&codec_);
    avformat_close_input(&format_);
  }
  AvVideoFrames(const AvVideoFrames&) = delete;
  AvVideoFrames& operator=(const AvVideoFrames&) = delete;

  const VideoInfo& info() const override { return info_; }

  bool next(Image& image) override {
    for (;;) {
      const int rc = avcodec_receive_frame(codec_, frame_);
      if (rc == 0) {
        convert(image);
        av_frame_unref(frame_);
        return true;
      }
      if (rc == AVERROR_EOF) return false;
      if (rc != AVERROR(EAGAIN)) fail("cannot decode", rc);
      feed();
    }
  }

 private:
  std::string path_;
  VideoInfo info_;
  AVFormatContext* format_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVPacket* packet_ = nullptr;
  AVFrame* frame_ = nullptr;
  SwsContext* sws_ = nullptr;
  int stream_ = -1;
  int sws_w_ = 0, sws_h_ = 0, sws_format_ = -1;
  bool flushed_ = false;

  [[noreturn]] void fail(const std::string& what, int rc) const {
    throw std::runtime_error(what + " " + path_ + ": " + avError(rc));
  }

  // One packet of the video stream to the decoder, or the flush at the end of the file.
  void feed() {
    if (flushed_) fail("cannot decode", AVERROR_EOF);
    for (;;) {
      int rc = av_read_frame(format_, packet_);
      if (rc == AVERROR_EOF) {
        flushed_ = true;
        if ((rc = avcodec_send_packet(codec_, nullptr)) < 0) fail("cannot flush the decoder of", rc);
        return;
      }
      if (rc < 0) fail("cannot read packets of", rc);
      const bool ours = packet_->stream_index == stream_;
      if (ours) rc = avcodec_send_packet(codec_, packet_);
      av_packet_unref(packet_);
      if (rc < 0) fail("cannot decode", rc);
      if (ours) return;
    }
  }

  // As ccsim's own first-frame decoder (engine/render): BT.709 coefficients, the stream's range to full-range RGBA.
  void convert(Image& image) {
    const AVFrame* f = frame_;
    if (sws_ == nullptr || f->width != sws_w_ || f->height != sws_h_ || f->format != sws_format_) {
      sws_freeContext(sws_);
      sws_ = sws_getContext(f->width, f->height, static_cast<AVPixelFormat>(f->format), f->width, f->height,
                            AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr, nullptr, nullptr);
      if (sws_ == nullptr) throw std::runtime_error("cannot convert the frames of " + path_ + " to RGBA");
      if (f->colorspace == AVCOL_SPC_BT709 || f->colorspace == AVCOL_SPC_UNSPECIFIED) {
        const int* coefficients = sws_getCoefficients(SWS_CS_ITU709);
        sws_setColorspaceDetails(sws_, coefficients, f->color_range == AVCOL_RANGE_JPEG ? 1 : 0, coefficients, 1, 0,
                                 1 << 16, 1 << 16);
      }
      sws_w_ = f->width;
      sws_h_ = f->height;
      sws_format_ = f->format;
    }
    image.width = f->width;
    image.height = f->height;
    image.rgba.resize(static_cast<std::size_t>(f->width) * static_cast<std::size_t>(f->height) * 4);
    std::uint8_t* dst[1] = {image.rgba.data()};
    const int dst_stride[1] = {4 * f->width};
    sws_scale(sws_, f->data, f->linesize, 0, f->height, dst, dst_stride);
  }
};

class Backend final : public MediaBackend {
 public:
  Image readPng(const std::string& path) const override {
    try {
      return render::readPng(path);
    } catch (const std::exception& e) {
      throw std::runtime_error(e.what());
    }
  }
  void writePng(const std::string& path, const Image& image) const override {
    try {
      render::writePng(path, image, 6);
    } catch (const std::exception& e) {
      throw std::runtime_error(e.what());
    }
  }
  std::unique_ptr<VideoFrames> openVideo(const std::string& path) const override {
    return std::make_unique<AvVideoFrames>(path);
  }
};

}  // namespace
}  // namespace ccsim::compare

// The module's one entry point (media_loader.cpp looks it up by this name).
extern "C" __attribute__((visibility("default"))) const ccsim::compare::MediaBackend* ccsim_compare_media_backend() {
  static const ccsim::compare::Backend backend;
  return &backend;
}
