#pragma once
// Writes an Image as an 8-bit RGB PNG (libpng), to a temporary name renamed
// into place, so a PNG under its final name is always complete.

#include <filesystem>

#include "render/image.h"

namespace wiper::render {

// Throws RenderError naming the file when it cannot be written.
void write_png(const std::filesystem::path& file, const Image& image);
// Reads an 8-bit RGB or RGBA PNG back (alpha dropped): for tests and tools.
Image read_png(const std::filesystem::path& file);

}  // namespace wiper::render
