// libpng reports errors by longjmp. Every function here that calls setjmp keeps only
// trivially destructible locals (raw pointers, integers), so the jump skips no destructor;
// the C++ objects (vectors, the handle owner) live in the callers.
#include "fxr/host_sim/png_codec.hpp"

#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <new>
#include <utility>

namespace fxr::host_sim {
namespace {

/// What the libpng callbacks see: the memory to read from or write to, and the first error.
struct PngIo {
  std::vector<uint8_t>* sink = nullptr;
  const uint8_t* source = nullptr;
  std::size_t source_size = 0;
  std::size_t source_pos = 0;
  char error[256] = {};
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* io = static_cast<PngIo*>(png_get_error_ptr(png));
  static_cast<void>(std::snprintf(io->error, sizeof io->error, "%s", message));
  png_longjmp(png, 1);
}

void on_warning(png_structp /*png*/, png_const_charp /*message*/) {}  // not errors: ignored

void write_bytes(png_structp png, png_bytep data, std::size_t length) {
  auto* io = static_cast<PngIo*>(png_get_io_ptr(png));
  bool stored = true;
  try {
    io->sink->insert(io->sink->end(), data, data + length);
  } catch (const std::bad_alloc&) {
    stored = false;
  }
  if (!stored) {
    png_error(png, "out of memory");  // outside the try block: longjmp leaves no handler
  }
}

void flush_nothing(png_structp /*png*/) {}

void read_bytes(png_structp png, png_bytep data, std::size_t length) {
  auto* io = static_cast<PngIo*>(png_get_io_ptr(png));
  if (io->source_size - io->source_pos < length) {
    png_error(png, "truncated file");
  }
  std::copy(io->source + io->source_pos, io->source + io->source_pos + length, data);
  io->source_pos += length;
}

/// Owns the libpng structures so they are freed on every path of the callers.
struct WriteHandles {
  png_structp png;
  png_infop info;
  explicit WriteHandles(PngIo* io)
      : png(png_create_write_struct(PNG_LIBPNG_VER_STRING, io, on_error, on_warning)),
        info(png == nullptr ? nullptr : png_create_info_struct(png)) {}
  ~WriteHandles() { png_destroy_write_struct(&png, &info); }
  WriteHandles(const WriteHandles&) = delete;
  WriteHandles& operator=(const WriteHandles&) = delete;
  WriteHandles(WriteHandles&&) = delete;
  WriteHandles& operator=(WriteHandles&&) = delete;
};

struct ReadHandles {
  png_structp png;
  png_infop info;
  explicit ReadHandles(PngIo* io)
      : png(png_create_read_struct(PNG_LIBPNG_VER_STRING, io, on_error, on_warning)),
        info(png == nullptr ? nullptr : png_create_info_struct(png)) {}
  ~ReadHandles() { png_destroy_read_struct(&png, &info, nullptr); }
  ReadHandles(const ReadHandles&) = delete;
  ReadHandles& operator=(const ReadHandles&) = delete;
  ReadHandles(ReadHandles&&) = delete;
  ReadHandles& operator=(ReadHandles&&) = delete;
};

bool write_png_rows(png_structp png, png_infop info, PngIo* io, const Image& image,
                    png_bytep* rows) {
  if (setjmp(png_jmpbuf(png)) != 0) {
    return false;
  }
  png_set_write_fn(png, io, write_bytes, flush_nothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), image.bit_depth,
               image.channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);  // 16-bit samples are big-endian in memory, as PNG wants
  png_write_end(png, nullptr);
  return true;
}

struct PngShape {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int channels = 0;
  int bit_depth = 0;
};

/// Read the header and set up the transforms to grey/RGB at 8 or 16 bits.
bool read_png_header(png_structp png, png_infop info, PngShape* shape) {
  if (setjmp(png_jmpbuf(png)) != 0) {
    return false;
  }
  png_set_user_limits(png, kMaxImageSide, kMaxImageSide);
  png_read_info(png, info);
  png_set_palette_to_rgb(png);
  png_set_expand_gray_1_2_4_to_8(png);
  png_set_strip_alpha(png);
  static_cast<void>(png_set_interlace_handling(png));
  png_read_update_info(png, info);
  shape->width = png_get_image_width(png, info);
  shape->height = png_get_image_height(png, info);
  shape->channels = png_get_channels(png, info);
  shape->bit_depth = png_get_bit_depth(png, info);
  return true;
}

bool read_png_rows(png_structp png, png_infop info, png_bytep* rows) {
  if (setjmp(png_jmpbuf(png)) != 0) {
    return false;
  }
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

std::vector<png_bytep> row_pointers(Image* image) {
  std::vector<png_bytep> rows(static_cast<std::size_t>(image->height));
  for (std::size_t y = 0; y < rows.size(); ++y) {
    rows[y] = image->data.data() + y * image->row_bytes();
  }
  return rows;
}

}  // namespace

Result encode_png(const Image& image, std::vector<uint8_t>* out) {
  if (!image.valid()) {
    return Result::error("invalid image (size, channels or bit depth)");
  }
  PngIo io;
  out->clear();
  io.sink = out;
  WriteHandles handles(&io);
  if (handles.info == nullptr) {
    return Result::error("libpng: cannot create the write structures");
  }
  // libpng takes non-const row pointers even for writing; it does not modify them.
  Image& pixels = const_cast<Image&>(image);
  std::vector<png_bytep> rows = row_pointers(&pixels);
  if (!write_png_rows(handles.png, handles.info, &io, image, rows.data())) {
    return Result::error(std::string("libpng: ") + io.error);
  }
  return Result();
}

Result decode_png(const uint8_t* data, std::size_t size, const std::string& name, Image* out) {
  if (size < 8 || png_sig_cmp(data, 0, 8) != 0) {
    return Result::error(echo_path(name) + ": not a PNG file");
  }
  PngIo io;
  io.source = data;
  io.source_size = size;
  ReadHandles handles(&io);
  if (handles.info == nullptr) {
    return Result::error(echo_path(name) + ": libpng: cannot create the read structures");
  }
  png_set_read_fn(handles.png, &io, read_bytes);
  PngShape shape;
  if (!read_png_header(handles.png, handles.info, &shape)) {
    return Result::error(echo_path(name) + ": " + io.error);
  }
  if ((shape.channels != 1 && shape.channels != 3) ||
      (shape.bit_depth != 8 && shape.bit_depth != 16)) {
    return Result::error(echo_path(name) + ": unsupported PNG layout");
  }
  Image image = Image::make(static_cast<int32_t>(shape.width), static_cast<int32_t>(shape.height),
                            shape.channels, shape.bit_depth);
  std::vector<png_bytep> rows = row_pointers(&image);
  if (!read_png_rows(handles.png, handles.info, rows.data())) {
    return Result::error(echo_path(name) + ": " + io.error);
  }
  *out = std::move(image);
  return Result();
}

}  // namespace fxr::host_sim
