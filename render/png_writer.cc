#include "render/png_writer.h"

#include <system_error>

#include <png.h>

#include "render/render_error.h"

namespace wiper::render {

void write_png(const std::filesystem::path& file, const Image& image) {
  // libpng's simplified API: errors come back as a return value and a message,
  // never as a longjmp through our frames.
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  const std::filesystem::path partial = file.string() + ".partial";
  if (!png_image_write_to_file(&png, partial.c_str(), 0, image.pixels.data(), image.width * 3, nullptr)) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw RenderError("cannot write " + file.string() + ": " + png.message);
  }
  std::error_code error;
  std::filesystem::rename(partial, file, error);
  if (error) throw RenderError("cannot write " + file.string() + ": " + error.message());
}

Image read_png(const std::filesystem::path& file) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, file.c_str()))
    throw RenderError("cannot read " + file.string() + ": " + png.message);
  png.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr)) {
    png_image_free(&png);
    throw RenderError("cannot read " + file.string() + ": " + png.message);
  }
  return image;
}

}  // namespace wiper::render
