#include "mpm/render/bitmap_font.h"

#include <gtest/gtest.h>

namespace mpm::render {
namespace {

constexpr Rgb kInk{0, 0, 0};
constexpr Rgb kPaper{255, 255, 255};

int inkIn(const Image& image, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) n += image.contains(x, y) && image.at(x, y) == kInk;
  }
  return n;
}

TEST(BitmapFont, GlyphsAreFiveBySevenWithAColumnBetween) {
  EXPECT_EQ(font::textWidth("", 1), 0);
  EXPECT_EQ(font::textWidth("1", 1), 5);
  EXPECT_EQ(font::textWidth("-pi", 1), 17);
  EXPECT_EQ(font::textWidth(std::string("2") + font::kPi, 2), 22);
  EXPECT_EQ(font::glyphCount(std::string("-") + font::kPi + "/2"), 4);

  Image image(40, 10, kPaper);
  font::drawText(image, 1, 1, "1-", kInk);
  // '1': a stem in the middle column, rows 0-6, and a foot of three.
  for (int y = 1; y <= 7; ++y) EXPECT_EQ(image.at(3, y), kInk) << y;
  EXPECT_EQ(image.at(1, 4), kPaper);
  EXPECT_EQ(inkIn(image, 1, 1, 6, 8), 10);
  // '-': one row of five at the middle, one column after the '1'.
  EXPECT_EQ(inkIn(image, 7, 4, 12, 5), 5);
  EXPECT_EQ(inkIn(image, 7, 1, 12, 8), 5);
  EXPECT_EQ(inkIn(image, 0, 0, 40, 10), 15);
  EXPECT_EQ(inkIn(image, 6, 0, 7, 10), 0);  // the space between
}

TEST(BitmapFont, ScaleUpwardsAndClipping) {
  Image image(30, 30, kPaper);
  font::drawText(image, 0, 0, "-", kInk, 3);
  EXPECT_EQ(inkIn(image, 0, 0, 30, 30), 5 * 3 * 3);
  EXPECT_EQ(inkIn(image, 0, 9, 15, 12), 45);  // row 3 of the glyph, three pixels tall

  Image up(10, 30, kPaper);
  font::drawTextUp(up, 1, 20, "-", kInk);
  // Turned: the bar is a column, 5 tall, up from y = 19, three pixels right of x = 1.
  EXPECT_EQ(inkIn(up, 4, 15, 5, 20), 5);
  EXPECT_EQ(inkIn(up, 0, 0, 10, 30), 5);

  Image small(4, 4, kPaper);
  font::drawText(small, -2, -2, "#~x", kInk);  // partly and wholly off the image: no crash
  font::drawText(small, 100, 100, "A", kInk);
  EXPECT_GT(inkIn(small, 0, 0, 4, 4), 0);
}

TEST(BitmapFont, UnknownCharactersAreBoxes) {
  Image image(12, 9, kPaper);
  font::drawText(image, 1, 1, "\xc3\xa9", kInk);  // e acute: one hollow box
  EXPECT_EQ(font::glyphCount("\xc3\xa9"), 1);
  EXPECT_EQ(inkIn(image, 1, 1, 6, 8), 2 * 5 + 2 * 5);
}

}  // namespace
}  // namespace mpm::render
