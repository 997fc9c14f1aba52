#pragma once
// A small built-in bitmap font (5 x 7 pixel glyphs in 6 x 9 cells) for the
// frames' text line: digits, letters (lower case is drawn as upper case) and
// the punctuation of numbers and units. Unknown characters draw as '?'.

#include <string_view>

#include "render/image.h"

namespace wiper::render {

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7;
inline constexpr int kCellWidth = 6, kCellHeight = 9;

// Draws `text` with its top-left corner at (x, y), each font pixel a
// scale x scale square. Returns the x after the last character.
int draw_text(Image& image, int x, int y, std::string_view text, Rgb colour, int scale = 1);
int text_width(std::string_view text, int scale = 1);

}  // namespace wiper::render
