// Fonts, text measuring and word wrapping for the chart.
#include "plot/chart_text.hpp"

namespace voltra::plot {
namespace {

bool continuationByte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// The longest prefix of `word` that fits in `width`, in whole UTF-8 sequences; at least
// one character, so that cutting always progresses.
std::size_t fittingPrefix(cairo_t* cr, const std::string& word, double width) {
  auto next = [&](std::size_t i) {
    do ++i;
    while (i < word.size() && continuationByte(word[i]));
    return i;
  };
  std::size_t fits = next(0);
  for (std::size_t i = next(fits); i <= word.size() && textWidth(cr, word.substr(0, i)) <= width; i = next(i)) fits = i;
  return fits;
}

}  // namespace

void useFont(cairo_t* cr, TextRole role) {
  // fontconfig resolves "sans-serif" to the system's default face (DejaVu Sans on Debian).
  const bool bold = role == TextRole::kTitle;
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  constexpr double kSizes[] = {22.0, 15.0, 14.0, 10.0};
  cairo_set_font_size(cr, kSizes[int(role)]);
}

double textWidth(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  return extents.x_advance;
}

void showText(cairo_t* cr, double x, double y, const std::string& text) {
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
}

std::vector<std::string> wrapText(cairo_t* cr, const std::string& text, double width) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    std::string word = text.substr(start, end - start);
    start = end + 1;
    if (word.empty()) continue;
    const std::string joined = line.empty() ? word : line + " " + word;
    if (textWidth(cr, joined) <= width) {
      line = joined;
      continue;
    }
    if (!line.empty()) lines.push_back(line);
    line.clear();
    while (!word.empty() && textWidth(cr, word) > width) {
      const std::size_t cut = fittingPrefix(cr, word, width);
      lines.push_back(word.substr(0, cut));
      word.erase(0, cut);
    }
    line = word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace voltra::plot
