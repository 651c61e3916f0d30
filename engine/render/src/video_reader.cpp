// Reading videos back: the frame decoder (video_reader.hpp), the probe and the first frame (image_io.hpp).
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <cstdint>

#include "av_input.hpp"
#include "ccsim/render/video_reader.hpp"

namespace ccsim::render {

struct VideoReader::Impl {
  std::string path;
  VideoInput input;
  VideoStreamInfo info;
  AVCodecContext* codec = nullptr;
  AVPacket* packet = nullptr;
  AVFrame* frame = nullptr;
  SwsContext* sws = nullptr;
  int sws_w = 0, sws_h = 0, sws_format = -1;
  bool flushed = false;

  explicit Impl(const std::string& p) : path(p), input(p) {
    const AVStream* s = input.videoStream();
    const AVCodec* decoder = avcodec_find_decoder(s->codecpar->codec_id);
    if (decoder == nullptr) throw OutputError("no decoder for the video stream of " + path);
    codec = avcodec_alloc_context3(decoder);
    packet = av_packet_alloc();
    frame = av_frame_alloc();
    if (codec == nullptr || packet == nullptr || frame == nullptr) {
      release();
      throw OutputError("out of memory decoding " + path);
    }
    int rc = avcodec_parameters_to_context(codec, s->codecpar);
    if (rc < 0) fail("bad codec parameters in", rc);
    codec->thread_count = 1;  // decoding is bit-exact at any thread count; one keeps memory flat
    if ((rc = avcodec_open2(codec, decoder, nullptr)) < 0) fail("cannot open the decoder for", rc);
    info.width = s->codecpar->width;
    info.height = s->codecpar->height;
    info.codec = avcodec_get_name(s->codecpar->codec_id);
    const AVRational rate = s->avg_frame_rate.num > 0 ? s->avg_frame_rate : s->r_frame_rate;
    info.fps = rate.den != 0 && rate.num > 0 ? av_q2d(rate) : 0.0;
  }
  ~Impl() { release(); }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void release() {
    sws_freeContext(sws);
    sws = nullptr;
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
  }

  [[noreturn]] void fail(const std::string& what, int rc) {
    release();  // a constructor's failure: the destructor will not run
    throw OutputError(what + " " + path + ": " + avError(rc));
  }
  [[noreturn]] void failDecoding(const std::string& what, int rc) const {
    throw OutputError(what + " " + path + ": " + avError(rc));
  }

  bool next(Image& image) {
    for (;;) {
      const int rc = avcodec_receive_frame(codec, frame);
      if (rc == 0) {
        convert(image);
        av_frame_unref(frame);
        return true;
      }
      if (rc == AVERROR_EOF) return false;
      if (rc != AVERROR(EAGAIN)) failDecoding("cannot decode", rc);
      feed();
    }
  }

  // One packet of the video stream to the decoder, or the flush at the end of the file.
  void feed() {
    if (flushed) failDecoding("cannot decode", AVERROR_EOF);
    for (;;) {
      int rc = av_read_frame(input.format, packet);
      if (rc == AVERROR_EOF) {
        flushed = true;
        if ((rc = avcodec_send_packet(codec, nullptr)) < 0) failDecoding("cannot flush the decoder of", rc);
        return;
      }
      if (rc < 0) failDecoding("cannot read packets of", rc);
      const bool ours = packet->stream_index == input.stream;
      if (ours) rc = avcodec_send_packet(codec, packet);
      av_packet_unref(packet);
      if (rc < 0) failDecoding("cannot decode", rc);
      if (ours) return;
    }
  }

  // BT.709 coefficients (or the stream's own when it says otherwise), the stream's range to full-range RGBA.
  void convert(Image& image) {
    const AVFrame* f = frame;
    if (sws == nullptr || f->width != sws_w || f->height != sws_h || f->format != sws_format) {
      sws_freeContext(sws);
      sws = sws_getContext(f->width, f->height, static_cast<AVPixelFormat>(f->format), f->width, f->height,
                           AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr, nullptr, nullptr);
      if (sws == nullptr) throw OutputError("cannot convert the frames of " + path + " to RGBA");
      if (f->colorspace == AVCOL_SPC_BT709 || f->colorspace == AVCOL_SPC_UNSPECIFIED) {
        const int* coefficients = sws_getCoefficients(SWS_CS_ITU709);
        sws_setColorspaceDetails(sws, coefficients, f->color_range == AVCOL_RANGE_JPEG ? 1 : 0, coefficients, 1, 0,
                                 1 << 16, 1 << 16);
      }
      sws_w = f->width;
      sws_h = f->height;
      sws_format = f->format;
    }
    image.width = f->width;
    image.height = f->height;
    image.rgba.resize(static_cast<std::size_t>(f->width) * static_cast<std::size_t>(f->height) * 4);
    std::uint8_t* dst[1] = {image.rgba.data()};
    const int dst_stride[1] = {4 * f->width};
    sws_scale(sws, f->data, f->linesize, 0, f->height, dst, dst_stride);
  }
};

VideoReader::VideoReader(const std::string& path) {
  av_log_set_level(AV_LOG_ERROR);
  impl_ = std::make_unique<Impl>(path);
}

VideoReader::~VideoReader() = default;

const VideoStreamInfo& VideoReader::info() const { return impl_->info; }

bool VideoReader::next(Image& frame) { return impl_->next(frame); }

VideoProbe probeVideo(const std::string& path) {
  const VideoInput in(path);
  const AVStream* stream = in.videoStream();
  VideoProbe probe;
  probe.codec = avcodec_get_name(stream->codecpar->codec_id);
  probe.width = stream->codecpar->width;
  probe.height = stream->codecpar->height;
  const char* primaries = av_color_primaries_name(stream->codecpar->color_primaries);
  probe.color_primaries = primaries != nullptr ? primaries : "unknown";
  if (in.format->duration != AV_NOPTS_VALUE) {
    probe.duration_s = static_cast<double>(in.format->duration) / AV_TIME_BASE;
  }
  const AVRational rate = stream->avg_frame_rate.num > 0 ? stream->avg_frame_rate : stream->r_frame_rate;
  probe.fps = rate.den != 0 ? av_q2d(rate) : 0.0;
  AVPacket* packet = av_packet_alloc();
  if (packet == nullptr) throw OutputError("out of memory probing " + path);
  for (;;) {
    const int rc = av_read_frame(in.format, packet);
    if (rc == AVERROR_EOF) break;
    if (rc < 0) {
      av_packet_free(&packet);
      throw OutputError("cannot read packets of " + path + ": " + avError(rc));
    }
    if (packet->stream_index == in.stream) ++probe.frames;
    av_packet_unref(packet);
  }
  av_packet_free(&packet);
  return probe;
}

Image decodeFirstFrame(const std::string& path) {
  VideoReader reader(path);
  Image image;
  if (!reader.next(image)) throw OutputError("no decodable frame in " + path);
  return image;
}

}  // namespace ccsim::render
