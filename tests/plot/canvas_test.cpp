// The plot module's primitives, exactly where exactness is possible: coverage of lines,
// discs and dashes, glyph placement and rotation, decade axes.
#include <cmath>

#include <gtest/gtest.h>

#include "plot/bitmap_font.hpp"
#include "plot/canvas.hpp"
#include "plot/log_axis.hpp"

namespace voltra::plot {
namespace {

constexpr Color kWhite{1.0f, 1.0f, 1.0f, 1.0f};
constexpr Color kBlack{0.0f, 0.0f, 0.0f, 1.0f};

bool isBlack(const Canvas& canvas, int x, int y) { return canvas.pixel(x, y).r < 0.01f; }
bool isWhite(const Canvas& canvas, int x, int y) { return canvas.pixel(x, y).r > 0.99f; }

double inkSum(const Canvas& canvas) {
  double sum = 0.0;
  for (int y = 0; y < canvas.height(); ++y) {
    for (int x = 0; x < canvas.width(); ++x) sum += 1.0 - canvas.pixel(x, y).r;
  }
  return sum;
}

TEST(Canvas, BlendsByCoverageAndKeepsOpacity) {
  Canvas canvas(2, 1, kWhite);
  canvas.blend(0, 0, kBlack, 0.25f);
  EXPECT_NEAR(canvas.pixel(0, 0).r, 0.75f, 1e-6);
  EXPECT_FLOAT_EQ(canvas.pixel(0, 0).a, 1.0f);
  canvas.blend(5, 0, kBlack, 1.0f);  // outside: ignored
  EXPECT_TRUE(isWhite(canvas, 1, 0));
}

TEST(Canvas, HorizontalLineCoversItsWidthExactly) {
  Canvas canvas(40, 20, kWhite);
  canvas.line({5.0, 10.0}, {35.0, 10.0}, 4.0, kBlack);  // covers y in [8, 12]
  for (int y = 8; y < 12; ++y) EXPECT_TRUE(isBlack(canvas, 20, y)) << y;
  EXPECT_TRUE(isWhite(canvas, 20, 7));
  EXPECT_TRUE(isWhite(canvas, 20, 12));
  // Round caps: two half discs beyond the ends.
  EXPECT_NEAR(inkSum(canvas), 30.0 * 4.0 + M_PI * 4.0, 1.5);
}

TEST(Canvas, DiscAreaIsPiRSquared) {
  Canvas canvas(64, 64, kWhite);
  canvas.disc({32.0, 32.0}, 10.0, kBlack);
  EXPECT_NEAR(inkSum(canvas), M_PI * 100.0, 2.0);
}

TEST(Canvas, DashedPolylineLeavesGapsAndTurnsCorners) {
  Canvas solid(100, 100, kWhite), dashed(100, 100, kWhite);
  const Point path[3] = {{10.0, 10.0}, {90.0, 10.0}, {90.0, 90.0}};
  solid.polyline(path, 2.0, kBlack);
  dashed.polyline(path, 2.0, kBlack, {10.0, 10.0});
  EXPECT_TRUE(isBlack(dashed, 15, 10));   // first dash: arc length 0..10
  EXPECT_TRUE(isWhite(dashed, 25, 10));   // first gap: 10..20
  EXPECT_TRUE(isBlack(dashed, 90, 35));   // arc length 105.5: a dash on the second leg
  EXPECT_TRUE(isWhite(dashed, 90, 45));   // arc length 115.5: a gap
  // Half the length is drawn, plus a round cap at each end of every dash.
  EXPECT_NEAR(inkSum(dashed) / inkSum(solid), (20.0 + M_PI) / 40.0, 0.04);
}

TEST(Canvas, PolylineJoinsDoNotDarkenTranslucentInk) {
  Canvas canvas(40, 40, kWhite);
  const Point path[3] = {{5.0, 20.0}, {20.0, 20.0}, {35.0, 20.0}};
  canvas.polyline(path, 3.0, {0.0f, 0.0f, 0.0f, 0.5f});
  EXPECT_NEAR(canvas.pixel(20, 20).r, 0.5f, 1e-6);
  EXPECT_NEAR(canvas.pixel(10, 20).r, 0.5f, 1e-6);
}

TEST(Canvas, ClipLimitsDrawing) {
  Canvas canvas(20, 20, kWhite);
  canvas.setClip({0.0, 0.0, 10.0, 20.0});
  canvas.fillRect({0.0, 0.0, 20.0, 20.0}, kBlack);
  EXPECT_TRUE(isBlack(canvas, 9, 5));
  EXPECT_TRUE(isWhite(canvas, 10, 5));
}

TEST(Canvas, ConvexPolygonFillsItsInside) {
  Canvas canvas(40, 40, kWhite);
  const Point square[4] = {{10.0, 10.0}, {30.0, 10.0}, {30.0, 30.0}, {10.0, 30.0}};
  canvas.convexPolygon(square, kBlack);
  EXPECT_NEAR(inkSum(canvas), 400.0, 1e-3);
  Canvas outlined(40, 40, kWhite);
  const Point reversed[4] = {{10.0, 30.0}, {30.0, 30.0}, {30.0, 10.0}, {10.0, 10.0}};
  outlined.convexPolygon(reversed, kBlack, 2.0);
  EXPECT_TRUE(isWhite(outlined, 20, 20));
  EXPECT_TRUE(isBlack(outlined, 10, 20));
}

TEST(BitmapFont, GlyphsAreWhereTheTextSaysTheyAre) {
  // 'T': a full top row and a centre stem.
  for (int c = 0; c < kGlyphWidth; ++c) EXPECT_TRUE(glyphPixel('T', c, 0));
  for (int r = 1; r < kGlyphHeight; ++r) {
    EXPECT_TRUE(glyphPixel('T', 2, r));
    EXPECT_FALSE(glyphPixel('T', 0, r));
  }
  for (int r = 0; r < kGlyphRows; ++r) {
    for (int c = 0; c < kGlyphWidth; ++c) EXPECT_FALSE(glyphPixel(' ', c, r));
  }
  // Descenders hang below the baseline; other lowercase letters do not.
  EXPECT_TRUE(glyphPixel('p', 0, kGlyphRows - 1));
  EXPECT_FALSE(glyphPixel('o', 1, kGlyphHeight));
  EXPECT_TRUE(glyphPixel('o', 1, kGlyphHeight - 1));
  // Every printable character but the space draws something; unknown ones draw '?'.
  for (char ch = 33; ch < 127; ++ch) {
    bool any = false;
    for (int r = 0; r < kGlyphRows; ++r) {
      for (int c = 0; c < kGlyphWidth; ++c) any = any || glyphPixel(ch, c, r);
    }
    EXPECT_TRUE(any) << ch;
  }
  EXPECT_EQ(glyphPixel('\x01', 2, 6), glyphPixel('?', 2, 6));
  EXPECT_EQ(textWidth("ab", 2), (2 * kCellWidth - 1) * 2);
}

TEST(BitmapFont, DrawsScaledAndUpwards) {
  Canvas canvas(40, 40, kWhite);
  drawText(canvas, 4, 6, "T", 2, kBlack);
  EXPECT_TRUE(isBlack(canvas, 4, 6));    // top-left of the bar
  EXPECT_TRUE(isBlack(canvas, 13, 7));   // its right end, second pixel row of the scaled row
  EXPECT_TRUE(isWhite(canvas, 4, 8));    // below the bar, left of the stem
  EXPECT_TRUE(isBlack(canvas, 8, 19));   // the stem's foot
  Canvas up(40, 40, kWhite);
  drawTextUpwards(up, 4, 30, "T", 1, kBlack);
  // The top row of 'T' becomes the left column, reading upwards from y = 30.
  for (int c = 0; c < kGlyphWidth; ++c) EXPECT_TRUE(isBlack(up, 4, 29 - c)) << c;
  EXPECT_TRUE(isBlack(up, 10, 27));  // the stem's foot, at the right
  EXPECT_TRUE(isWhite(up, 10, 29));
}

TEST(LogAxis, SpansWholeDecadesAroundTheData) {
  const LogAxis a = LogAxis::enclosing(3.2, 740.0);
  EXPECT_EQ(a.minExponent, 0);
  EXPECT_EQ(a.maxExponent, 3);
  EXPECT_NEAR(a.fraction(10.0), 1.0 / 3.0, 1e-12);
  const LogAxis b = LogAxis::enclosing(2e-4, 3e-4);
  EXPECT_EQ(b.minExponent, -4);
  EXPECT_EQ(b.maxExponent, -3);
  const LogAxis c = LogAxis::enclosing(5.0, 5.0);  // one point: still a decade
  EXPECT_EQ(c.maxExponent - c.minExponent, 1);
  EXPECT_EQ(decadeLabel(-3), "1e-3");
  EXPECT_EQ(decadeLabel(-2), "0.01");
  EXPECT_EQ(decadeLabel(-1), "0.1");
  EXPECT_EQ(decadeLabel(0), "1");
  EXPECT_EQ(decadeLabel(3), "1000");
  EXPECT_EQ(decadeLabel(4), "1e4");
}

}  // namespace
}  // namespace voltra::plot
