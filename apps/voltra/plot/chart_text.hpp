// The chart's typography through cairo's toy text API: one sans-serif face at the sizes of
// its text roles, measuring, and greedy word wrapping to a width in pixels.
#pragma once

#include <string>
#include <vector>

#include <cairo.h>

namespace voltra::plot {

enum class TextRole { kTitle, kBody, kTick, kExponent };

// Line pitch of kBody text (the subtitle and the legend), in pixels.
inline constexpr double kBodyLineHeight = 20.0;

// Makes `role`'s face and size current on `cr`.
void useFont(cairo_t* cr, TextRole role);
// The advance of `text` in the current font.
double textWidth(cairo_t* cr, const std::string& text);
// `text` split at spaces into lines no wider than `width` in the current font; a word
// wider than that alone is cut between characters.
std::vector<std::string> wrapText(cairo_t* cr, const std::string& text, double width);
// `text` in the current font and source, its baseline starting at (x, y).
void showText(cairo_t* cr, double x, double y, const std::string& text);

}  // namespace voltra::plot
