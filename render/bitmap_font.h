#pragma once
// A small built-in bitmap font (5 x 7 pixel glyphs above the baseline, one
// row of descenders below it, in 6 x 9 cells) for the frames' text: digits,
// upper- and lower-case letters (so units read as written: "s", not "S") and
// the punctuation of numbers and units. Unknown characters draw as '?'.

#include <string_view>

#include "render/image.h"

namespace wiper::render {

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 8;
inline constexpr int kCellWidth = 6, kCellHeight = 9;

// Draws `text` with its top-left corner at (x, y), each font pixel a
// scale x scale square. Returns the x after the last character.
int draw_text(Image& image, int x, int y, std::string_view text, Rgb colour, int scale = 1);
int text_width(std::string_view text, int scale = 1);
// Whether `c` has a glyph of its own (else it draws as '?').
bool has_glyph(char c);

}  // namespace wiper::render
