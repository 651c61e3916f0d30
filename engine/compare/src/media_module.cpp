// The ccsim_compare_media module: PNG and video decoding for `ccsim compare` and `ccsim imgdiff`, loaded with dlopen
// by media_loader.cpp so that the ccsim executable does not link libpng or FFmpeg. Only std::runtime_error leaves it.
#include <memory>
#include <stdexcept>

#include "ccsim/compare/media.hpp"
#include "ccsim/render/image_io.hpp"
#include "ccsim/render/video_reader.hpp"

namespace ccsim::compare {
namespace {

// render::VideoReader behind the module's interface; only std::runtime_error leaves the module.
class AvVideoFrames final : public VideoFrames {
 public:
  explicit AvVideoFrames(const std::string& path) : reader_(open(path)) {}
  const VideoInfo& info() const override { return reader_->info(); }
  bool next(Image& image) override {
    try {
      return reader_->next(image);
    } catch (const std::exception& e) {
      throw std::runtime_error(e.what());
    }
  }

 private:
  static std::unique_ptr<render::VideoReader> open(const std::string& path) {
    try {
      return std::make_unique<render::VideoReader>(path);
    } catch (const std::exception& e) {
      throw std::runtime_error(e.what());
    }
  }
  std::unique_ptr<render::VideoReader> reader_;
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
