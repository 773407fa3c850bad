// A built-in fixed-width bitmap font for drawing labels into an Image without font files.
// Glyphs are 5x9 pixels (cap height 7, two rows of descender) on a 6-pixel advance; `scale`
// magnifies every font pixel to a scale x scale block. Text is printable ASCII: any other
// character (a UTF-8 sequence counts as one) is drawn as '?'. All drawing is clipped to the
// image: nothing is ever written outside it.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "sim/plot/image.h"

namespace sws::sim {

using Rgb = std::array<uint8_t, 3>;

// Font metrics in font pixels (multiply by the scale for image pixels).
inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 9;  // full cell height, descenders included
inline constexpr int kCapHeight = 7;    // rows above the baseline
inline constexpr int kGlyphAdvance = 6;

// Fills the rectangle with top-left (x, y) and size w x h, clipped to the image.
void FillRect(Image& image, int x, int y, int w, int h, const Rgb& color);

// Width in image pixels of `text` drawn at `scale`, from the first glyph's left edge to the last
// glyph's right edge (0 for empty text).
int TextWidth(const std::string& text, int scale);

// Height in image pixels of a line of text at `scale`, descenders included.
int TextHeight(int scale);

// Draws `text` left to right with its cell's top-left corner at (x, y); only glyph pixels are
// written (no background). `scale` must be >= 1.
void DrawText(Image& image, int x, int y, const std::string& text, const Rgb& color, int scale = 2);

// Draws `text` rotated 90 degrees counter-clockwise (reading bottom to top, glyph tops facing
// left), as for a y-axis label. (x, y) is the top-left corner of the rotated text's bounding
// box, which is TextHeight(scale) wide and TextWidth(text, scale) tall.
void DrawTextRotatedCcw(Image& image, int x, int y, const std::string& text, const Rgb& color,
                        int scale = 2);

}  // namespace sws::sim
