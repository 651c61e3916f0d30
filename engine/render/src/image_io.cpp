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

namespace {

// Any PNG to 8-bit RGBA, by libpng's own transforms: palette and grey to RGB, a tRNS chunk or a filler to alpha, and
// 16-bit samples scaled to 8 bits (rounded). No gamma handling: the samples are taken as they are stored, as ccsim
// writes them (the simplified API took 16-bit samples for linear light and re-encoded them: a 16-bit copy of an image
// read 99 % different). All locals are trivially destructible (libpng reports errors by longjmp); `image` and `rows`
// are the caller's.
bool readPngFile(std::FILE* file, Image& image, std::vector<png_bytep>& rows, PngErrorState& state, bool& too_large) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, pngError, pngWarning);
  if (png == nullptr) {
    std::snprintf(state.message, sizeof state.message, "png_create_read_struct failed");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    std::snprintf(state.message, sizeof state.message, "png_create_info_struct failed");
    return false;
  }
  if (setjmp(state.jump) != 0) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  // The header's size, before anything is allocated: a 69-byte file may declare 30000 x 30000 pixels (3.6 GB).
  if (static_cast<double>(w) * static_cast<double>(h) > static_cast<double>(kMaxPngPixels)) {
    std::snprintf(state.message, sizeof state.message, "it declares %u x %u pixels, more than %llu (16384 x 16384)",
                  static_cast<unsigned>(w), static_cast<unsigned>(h), static_cast<unsigned long long>(kMaxPngPixels));
    too_large = true;
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  const png_byte type = png_get_color_type(png, info);
  png_set_scale_16(png);
  png_set_packing(png);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS) != 0) png_set_tRNS_to_alpha(png);
  if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if ((type & PNG_COLOR_MASK_ALPHA) == 0 && png_get_valid(png, info, PNG_INFO_tRNS) == 0)
    png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != static_cast<std::size_t>(w) * 4) {
    std::snprintf(state.message, sizeof state.message, "unexpected row size after conversion to RGBA");
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  image.width = static_cast<int>(w);
  image.height = static_cast<int>(h);
  image.rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  rows.resize(h);
  for (png_uint_32 y = 0; y < h; ++y) rows[y] = image.rgba.data() + static_cast<std::size_t>(y) * w * 4;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

Image readPng(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw OutputError("cannot read PNG " + path + ": " + std::strerror(errno));
  unsigned char signature[8] = {};
  const bool is_png = std::fread(signature, 1, sizeof signature, file) == sizeof signature &&
                      png_sig_cmp(signature, 0, sizeof signature) == 0;
  std::rewind(file);
  if (!is_png) {
    std::fclose(file);
    throw OutputError("cannot read PNG " + path + ": Not a PNG file");
  }
  Image image;
  std::vector<png_bytep> rows;
  PngErrorState state{};
  bool too_large = false;
  const bool ok = readPngFile(file, image, rows, state, too_large);
  std::fclose(file);
  if (!ok) throw OutputError(std::string(too_large ? "cannot read PNG " : "cannot decode PNG ") + path + ": " +
                             state.message);
  return image;
}

}  // namespace ccsim::render
