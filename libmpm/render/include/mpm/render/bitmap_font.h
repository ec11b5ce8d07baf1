#pragma once
// A 5 x 7 pixel font for labels on raster pictures (axes, ticks, titles): printable ASCII and
// the Greek pi (UTF-8 "π"), drawn at an integer scale without anti-aliasing, so labels are
// the same pixels on every machine and need no font library. Anything else is a hollow box.

#include <string>

#include "mpm/render/image.h"

namespace mpm::render::font {

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 7;
constexpr int kAdvance = 6;  ///< a glyph and a column of space
/// The UTF-8 bytes of the one non-ASCII glyph.
constexpr const char* kPi = "\xcf\x80";

/// How many glyphs `text` draws (a multi-byte UTF-8 character is one).
int glyphCount(const std::string& text);
/// Width of `text` in pixels at `scale`, without the space after the last glyph.
int textWidth(const std::string& text, int scale = 1);

/// Draws `text` with the top-left corner of its first glyph at (x, y), clipped to the image.
void drawText(Image& image, int x, int y, const std::string& text, Rgb colour, int scale = 1);
/// Draws `text` turned a quarter turn anticlockwise (reading upwards), with the bottom-left
/// corner of its first glyph at (x, y).
void drawTextUp(Image& image, int x, int y, const std::string& text, Rgb colour, int scale = 1);

}  // namespace mpm::render::font
