// H.264/MP4 encoding (libx264 through libavcodec); reading back is video_reader.cpp.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/dict.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <vector>

#include "av_input.hpp"
#include "ccsim/render/image_io.hpp"
#include "ccsim/render/ordered_worker.hpp"

namespace ccsim::render {
namespace {

// swscale's colorspace tables: BT.709 matrix, full-range RGB on one side, MPEG-range YUV on the other.
void setBt709(SwsContext* sws, bool rgb_to_yuv) {
  const int* coefficients = sws_getCoefficients(SWS_CS_ITU709);
  // sws_setColorspaceDetails(ctx, inv_table, src_range, table, dst_range, brightness, contrast, saturation)
  sws_setColorspaceDetails(sws, coefficients, rgb_to_yuv ? 1 : 0, coefficients, rgb_to_yuv ? 0 : 1, 0, 1 << 16,
                           1 << 16);
}

}  // namespace

// Frames are converted and encoded on a worker thread while the caller renders the next ones (on two
// cores the encoder would otherwise wait for the renderer and vice versa). The queue is bounded, so memory
// stays flat whatever the video's length; frames are encoded strictly in order, so the output is the same
// bytes as a synchronous encode.
constexpr std::size_t kQueuedFrames = 3;

struct VideoWriter::Impl {
  std::string path;
  std::string partial;
  VideoConfig config;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  long frames = 0;    // accepted by addFrame
  long encoded = 0;   // sent to the encoder (worker thread)
  bool header_written = false;
  bool finished = false;

  // Last of the state it uses: destroyed (queue dropped, thread joined) before anything above.
  std::unique_ptr<OrderedWorker<std::vector<std::uint8_t>>> encoder;

  void encode(const std::uint8_t* rgba) {
    int rc = av_frame_make_writable(frame);  // the encoder may still hold the previous buffer
    if (rc < 0) fail("frame not writable", rc);
    const std::uint8_t* src[1] = {rgba};
    const int src_stride[1] = {4 * config.width};
    sws_scale(sws, src, src_stride, 0, config.height, frame->data, frame->linesize);
    frame->pts = encoded;  // frame k at t = k / fps
    if ((rc = avcodec_send_frame(codec, frame)) < 0) fail("cannot send a frame", rc);
    ++encoded;
    drain(false);
  }

  ~Impl() {
    encoder.reset();  // an unfinished file is deleted below: what is still queued is not encoded into it
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (format->pb != nullptr) avio_closep(&format->pb);
      avformat_free_context(format);
    }
    if (!finished) {
      std::error_code ec;
      std::filesystem::remove(partial, ec);  // an unfinished MP4 has no moov atom: unreadable
    }
  }

  [[noreturn]] void fail(const std::string& what, int rc) const {
    throw OutputError("video " + path + ": " + what + (rc < 0 ? ": " + avError(rc) : std::string()));
  }

  void drain(bool flushing) {
    for (;;) {
      const int rc = avcodec_receive_packet(codec, packet);
      if (rc == AVERROR(EAGAIN) || (flushing && rc == AVERROR_EOF)) return;
      if (rc < 0) fail("encoding failed", rc);
      // One frame per packet in the codec's 1/fps time base; without it the file is one frame short.
      if (packet->duration <= 0) packet->duration = 1;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      const int wrc = av_interleaved_write_frame(format, packet);  // takes ownership of the payload
      if (wrc < 0) fail("cannot write packet", wrc);
    }
  }
};

VideoWriter::VideoWriter(const std::string& path, const VideoConfig& config) : impl_(std::make_unique<Impl>()) {
  Impl& v = *impl_;
  v.path = path;
  v.partial = path + ".partial";
  v.config = config;
  if (config.width <= 0 || config.height <= 0 || config.width % 2 != 0 || config.height % 2 != 0) {
    throw OutputError("video " + path + ": width and height must be even and > 0 (yuv420p), got " +
                      std::to_string(config.width) + "x" + std::to_string(config.height));
  }
  if (config.fps <= 0) throw OutputError("video " + path + ": fps must be > 0, got " + std::to_string(config.fps));
  if (config.crf < 0 || config.crf > 51) throw OutputError("video " + path + ": crf must be 0..51");
  if (config.threads < 0) throw OutputError("video " + path + ": threads must be >= 0");

  // libx264 prints its settings at INFO level on every open; keep stderr for warnings unless the
  // application chose a level itself.
  if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_WARNING);
  const AVCodec* encoder = avcodec_find_encoder_by_name("libx264");
  if (encoder == nullptr) throw OutputError("video " + path + ": libavcodec has no libx264 encoder");
  // The temporary name has no .mp4 extension: name the muxer.
  int rc = avformat_alloc_output_context2(&v.format, nullptr, "mp4", v.partial.c_str());
  if (rc < 0 || v.format == nullptr) v.fail("cannot create the mp4 muxer", rc);
  v.stream = avformat_new_stream(v.format, nullptr);
  if (v.stream == nullptr) v.fail("cannot create a stream", 0);
  v.codec = avcodec_alloc_context3(encoder);
  if (v.codec == nullptr) v.fail("cannot allocate the encoder", 0);
  AVCodecContext* c = v.codec;
  c->width = config.width;
  c->height = config.height;
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  c->time_base = AVRational{1, config.fps};
  c->framerate = AVRational{config.fps, 1};
  c->sample_aspect_ratio = AVRational{1, 1};
  c->color_primaries = AVCOL_PRI_BT709;
  c->color_trc = AVCOL_TRC_BT709;
  c->colorspace = AVCOL_SPC_BT709;
  c->color_range = AVCOL_RANGE_MPEG;
  c->thread_count = config.threads;
  if ((v.format->oformat->flags & AVFMT_GLOBALHEADER) != 0) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if ((rc = av_opt_set(c->priv_data, "crf", std::to_string(config.crf).c_str(), 0)) < 0) v.fail("crf", rc);
  if ((rc = av_opt_set(c->priv_data, "preset", config.preset.c_str(), 0)) < 0) {
    v.fail("unknown x264 preset '" + config.preset + "'", rc);
  }
  if ((rc = avcodec_open2(c, encoder, nullptr)) < 0) v.fail("cannot open libx264", rc);
  if ((rc = avcodec_parameters_from_context(v.stream->codecpar, c)) < 0) v.fail("codec parameters", rc);
  v.stream->time_base = c->time_base;
  v.stream->avg_frame_rate = c->framerate;

  v.frame = av_frame_alloc();
  v.packet = av_packet_alloc();
  if (v.frame == nullptr || v.packet == nullptr) v.fail("out of memory", 0);
  v.frame->format = c->pix_fmt;
  v.frame->width = c->width;
  v.frame->height = c->height;
  v.frame->color_primaries = c->color_primaries;
  v.frame->color_trc = c->color_trc;
  v.frame->colorspace = c->colorspace;
  v.frame->color_range = c->color_range;
  if ((rc = av_frame_get_buffer(v.frame, 0)) < 0) v.fail("cannot allocate a frame", rc);
  v.sws = sws_getContext(c->width, c->height, AV_PIX_FMT_RGBA, c->width, c->height, AV_PIX_FMT_YUV420P,
                         SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (v.sws == nullptr) v.fail("cannot create the RGBA to YUV converter", 0);
  setBt709(v.sws, true);

  if ((rc = avio_open(&v.format->pb, v.partial.c_str(), AVIO_FLAG_WRITE)) < 0) v.fail("cannot open " + v.partial, rc);
  // faststart: the index (moov) goes before the frames when the file is finished, so that a browser or a slide
  // starts playing before it has the whole file.
  AVDictionary* muxer_options = nullptr;
  av_dict_set(&muxer_options, "movflags", "+faststart", 0);
  rc = avformat_write_header(v.format, &muxer_options);
  const int unused_options = av_dict_count(muxer_options);
  av_dict_free(&muxer_options);
  if (rc < 0) v.fail("cannot write the mp4 header", rc);
  if (unused_options != 0) v.fail("the mp4 muxer does not know movflags +faststart", AVERROR(EINVAL));
  v.header_written = true;
  v.encoder = std::make_unique<OrderedWorker<std::vector<std::uint8_t>>>(
      kQueuedFrames, [&v](std::vector<std::uint8_t>& rgba) { v.encode(rgba.data()); });
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::addFrame(const Image& image) {
  Impl& v = *impl_;
  if (v.finished) v.fail("addFrame after finish", 0);
  if (image.width != v.config.width || image.height != v.config.height ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4) {
    v.fail("frame is " + std::to_string(image.width) + "x" + std::to_string(image.height) + ", expected " +
               std::to_string(v.config.width) + "x" + std::to_string(v.config.height),
           0);
  }
  std::vector<std::uint8_t> buffer = v.encoder->recycled();
  buffer.assign(image.rgba.begin(), image.rgba.end());
  try {
    v.encoder->push(std::move(buffer));
  } catch (const std::logic_error&) {  // closed by a finish() that failed part-way
    v.fail("addFrame after finish", 0);
  }
  ++v.frames;
}

void VideoWriter::finish() {
  Impl& v = *impl_;
  if (v.finished) return;
  v.encoder->finish();  // encodes what is queued; rethrows an encoding failure
  int rc = avcodec_send_frame(v.codec, nullptr);
  if (rc < 0) v.fail("cannot flush the encoder", rc);
  v.drain(true);
  if ((rc = av_write_trailer(v.format)) < 0) v.fail("cannot write the mp4 trailer", rc);
  if ((rc = avio_closep(&v.format->pb)) < 0) v.fail("cannot close " + v.partial, rc);
  std::error_code ec;
  std::filesystem::rename(v.partial, v.path, ec);
  if (ec) v.fail("cannot rename " + v.partial + " into place: " + ec.message(), 0);
  v.finished = true;
}

long VideoWriter::framesWritten() const { return impl_->frames; }

}  // namespace ccsim::render
