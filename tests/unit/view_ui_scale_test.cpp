// The viewer's UI scale for HiDPI screens (apps/voltra/view/ui_scale.hpp): the content scale
// over the pixel ratio Dear ImGui already draws at, against the cases written out.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "view/ui_scale.hpp"

namespace voltra::view {
namespace {

TEST(ViewUiScale, ContentScaleOverThePixelRatio) {
  // Xvfb and a plain screen: 1.
  EXPECT_DOUBLE_EQ(chooseUiScale({1.0, 1.0}, {640, 480}, {640, 480}), 1.0);
  // X11 or Windows at 2x: the window is in pixels, so the UI itself doubles.
  EXPECT_DOUBLE_EQ(chooseUiScale({2.0, 2.0}, {1280, 960}, {1280, 960}), 2.0);
  // Retina: the framebuffer has twice the window's units; Dear ImGui draws at that ratio.
  EXPECT_DOUBLE_EQ(chooseUiScale({2.0, 2.0}, {1280, 960}, {640, 480}), 1.0);
  // 1.5x reported with a 1x framebuffer (X11 Xft.dpi 144), and the larger axis of an odd one.
  EXPECT_DOUBLE_EQ(chooseUiScale({1.5, 1.5}, {800, 600}, {800, 600}), 1.5);
  EXPECT_DOUBLE_EQ(chooseUiScale({1.0, 1.25}, {800, 600}, {800, 600}), 1.25);
}

TEST(ViewUiScale, TheOverrideWinsAndEverythingIsClamped) {
  EXPECT_DOUBLE_EQ(chooseUiScale({2.0, 2.0}, {1280, 960}, {1280, 960}, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(chooseUiScale({1.0, 1.0}, {640, 480}, {640, 480}, 3.0), 3.0);
  EXPECT_DOUBLE_EQ(chooseUiScale({1.0, 1.0}, {640, 480}, {640, 480}, 100.0), kMaxUiScale);
  EXPECT_DOUBLE_EQ(chooseUiScale({0.1, 0.1}, {640, 480}, {640, 480}), kMinUiScale);
  EXPECT_DOUBLE_EQ(chooseUiScale({0.0, 0.0}, {640, 480}, {640, 480}), 1.0);  // no report: unscaled
  EXPECT_DOUBLE_EQ(chooseUiScale({std::nan(""), 1.0}, {640, 480}, {640, 480}), 1.0);
}

TEST(ViewUiScale, AMinimisedWindowHasPixelRatioOne) {
  EXPECT_DOUBLE_EQ(pixelRatio({0, 0}, {640, 480}), 1.0);
  EXPECT_DOUBLE_EQ(pixelRatio({1280, 960}, {0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(pixelRatio({1280, 960}, {640, 480}), 2.0);
  EXPECT_DOUBLE_EQ(chooseUiScale({2.0, 2.0}, {0, 0}, {640, 480}), 2.0);
}

}  // namespace
}  // namespace voltra::view
