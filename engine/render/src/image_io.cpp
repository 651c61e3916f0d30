// PNG writing/reading with libpng.
#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <vector>

#include "ccsim/render/image_io.hpp"

namespace ccsim::render {
namespace {

struct PngErrorState {
  std::jmp_buf jump;
  char message[256];
};

void pngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  std::longjmp(state->jump, 1);
}

void pngWarning(png_structp, png_const_charp) {}

// All locals here are trivially destructible: libpng reports errors by longjmp.
bool writePngFile(std::FILE* file, const std::uint8_t* rgba, int width, int height, int zlib_level,
                  png_bytep* rows, PngErrorState& state) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, pngError, pngWarning);
  if (png == nullptr) {
    std::snprintf(state.message, sizeof state.message, "png_create_write_struct failed");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(state.message, sizeof state.message, "png_create_info_struct failed");
    return false;
  }
  if (setjmp(state.jump) != 0) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // Level 1 + SUB: ~4x faster than libpng's defaults for rendered frames at a modest size cost.
  png_set_compression_level(png, zlib_level);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  for (int y = 0; y < height; ++y) {
    rows[y] = const_cast<png_bytep>(rgba + static_cast<std::size_t>(y) * static_cast<std::size_t>(width) * 4);
  }
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void writePng(const std::string& path, const Image& image, int zlib_level) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4) {
    throw OutputError("cannot write " + path + ": image is " + std::to_string(image.width) + "x" +
                      std::to_string(image.height) + " with " + std::to_string(image.rgba.size()) + " bytes");
  }
  if (zlib_level < 0 || zlib_level > 9) {
    throw OutputError("cannot write " + path + ": zlib level must be 0..9, got " + std::to_string(zlib_level));
  }
  const std::string partial = path + ".partial";
  std::FILE* file = std::fopen(partial.c_str(), "wb");
  if (file == nullptr) throw OutputError("cannot open " + partial + " for writing: " + std::strerror(errno));
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  PngErrorState state{};
  const bool ok = writePngFile(file, image.rgba.data(), image.width, image.height, zlib_level, rows.data(), state);
  const bool closed = std::fclose(file) == 0;
  std::error_code ec;
  if (!ok || !closed) {
    std::filesystem::remove(partial, ec);
    throw OutputError("cannot write PNG " + path + ": " + (ok ? std::string("close failed") : state.message));
  }
  std::filesystem::rename(partial, path, ec);
  if (ec) {
    std::filesystem::remove(partial, ec);
    throw OutputError("cannot rename " + partial + " to " + path);
  }
}

// The most pixels a PNG may declare to be read (1 GiB decoded as RGBA): far beyond any frame or figure ccsim writes.
constexpr std::uint64_t kMaxPngPixels = std::uint64_t{16384} * 16384;

Image readPng(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
    throw OutputError("cannot read PNG " + path + ": " + png.message);
  }
  // The header's size, before anything is allocated: a 69-byte file may declare 30000 x 30000 pixels (3.6 GB decoded).
  if (static_cast<double>(png.width) * static_cast<double>(png.height) > static_cast<double>(kMaxPngPixels)) {
    png_image_free(&png);
    throw OutputError("cannot read PNG " + path + ": it declares " + std::to_string(png.width) + " x " +
                      std::to_string(png.height) + " pixels, more than " + std::to_string(kMaxPngPixels) +
                      " (16384 x 16384)");
  }
  png.format = PNG_FORMAT_RGBA;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  if (png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr) == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    throw OutputError("cannot decode PNG " + path + ": " + message);
  }
  return image;
}

}  // namespace ccsim::render
