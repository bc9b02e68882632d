// A 5 x 7 pixel bitmap font for printable ASCII (plus two rows of descenders), drawn at
// integer scales: enough for chart titles, tick labels and legends without a font
// library. Each glyph sits in a 6 x 11 cell (a column of spacing, descenders, a row of
// line gap); characters outside 32..126 draw as '?'.
#pragma once

#include <string_view>

#include "plot/canvas.hpp"

namespace voltra::plot {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;  // capitals and digits, top to baseline
inline constexpr int kGlyphRows = 9;    // with the descenders
inline constexpr int kCellWidth = 6;
inline constexpr int kLineHeight = 11;

// Whether pixel (column, row) of `c`'s glyph is set; row 0 is the top, rows 7 and 8 hang
// below the baseline.
bool glyphPixel(char c, int column, int row);

int textWidth(std::string_view text, int scale);
int textHeight(int scale);

// Left-to-right text whose glyph cells start at (x, y), the top-left corner.
void drawText(Canvas& canvas, int x, int y, std::string_view text, int scale, Color color);
// Text reading bottom to top (rotated a quarter turn counter-clockwise); (x, y) is the
// bottom-left corner of the first glyph cell, the text extends upwards from y.
void drawTextUpwards(Canvas& canvas, int x, int y, std::string_view text, int scale, Color color);

}  // namespace voltra::plot
