#include "mpm/render/cspace_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "mpm/render/bitmap_font.h"

namespace mpm::render {
namespace {

constexpr int kTickLength = 4;
constexpr int kGap = 3;                 // between a tick and its label
constexpr int kLineHeight = 10;         // a title line: a glyph and three rows
constexpr int kRoomAcross = 6 * 5 + 4;  // the widest label, "-3pi/2", and a space
constexpr int kRoomDown = font::kGlyphHeight + 3;

// k pi/2 as text: "0", "pi/2", "-pi", "3pi/2", "2pi".
std::string halfPiLabel(int k) {
  if (k == 0) return "0";
  const std::string sign = k < 0 ? "-" : "";
  const int a = std::abs(k);
  if (a % 2 == 1) return sign + (a == 1 ? "" : std::to_string(a)) + font::kPi + "/2";
  return sign + (a == 2 ? "" : std::to_string(a / 2)) + font::kPi;
}

std::string decimalLabel(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

std::vector<CspaceTick> cspaceTicks(const CspaceSlice& slice, std::size_t joint, int cell,
                                    int room) {
  const Lattice& lattice = slice.lattice();
  const int first = slice.firstDrawn(joint), last = first + slice.drawnCount(joint) - 1;
  const double delta = lattice.toRadians(joint, 1);
  // The centre of the cell of lattice value v, fractional between cells.
  auto offset = [&](double v) {
    return static_cast<int>(std::floor((v - first) * cell + 0.5 * cell));
  };
  const double quarter = 0.25 * lattice.units();  // pi/2 in lattice values
  int step = 1;
  while (step < 8 && quarter * step * cell < room) step *= 2;
  std::vector<CspaceTick> ticks;
  const int kmin = static_cast<int>(std::ceil(first / quarter - 1e-9));
  const int kmax = static_cast<int>(std::floor(last / quarter + 1e-9));
  for (int k = kmin; k <= kmax; ++k) {
    if (k % step != 0) continue;
    ticks.push_back({k * M_PI / 2, offset(k * quarter), halfPiLabel(k)});
  }
  if (ticks.size() < 2) {
    ticks.clear();
    for (int v : {first, last}) ticks.push_back({v * delta, offset(v), decimalLabel(v * delta)});
  }
  return ticks;
}

Image drawCspaceFigure(const CspaceSlice& slice, const std::vector<CspacePath>& paths, int cell,
                       const CspaceLabels& labels) {
  namespace cs = cspace_style;
  if (labels.title.size() > static_cast<std::size_t>(cs::kTitleLines)) {
    throw std::invalid_argument("a configuration-space figure has at most " +
                                std::to_string(cs::kTitleLines) + " title lines");
  }
  const Image cells = drawCspace(slice, paths, cell);
  const int gw = cells.width(), gh = cells.height();
  int width = cs::kMarginLeft + gw + cs::kMarginRight;
  for (const std::string& line : labels.title) width = std::max(width, 8 + font::textWidth(line));
  width = std::max(width, cs::kMarginLeft + font::textWidth(labels.across) + cs::kMarginRight);
  const int height = cs::kMarginTop + gh + cs::kMarginBottom;
  Image image(width, height, cspace_style::kFree);
  const int x0 = cs::kMarginLeft, y0 = cs::kMarginTop;
  for (int y = 0; y < gh; ++y) {
    std::copy(cells.row(y), cells.row(y) + 3 * gw, image.row(y0 + y) + 3 * x0);
  }
  // A frame one pixel outside the cells.
  image.fillRect(x0 - 1, y0 - 1, x0 + gw + 1, y0, cs::kInk);
  image.fillRect(x0 - 1, y0 + gh, x0 + gw + 1, y0 + gh + 1, cs::kInk);
  image.fillRect(x0 - 1, y0 - 1, x0, y0 + gh + 1, cs::kInk);
  image.fillRect(x0 + gw, y0 - 1, x0 + gw + 1, y0 + gh + 1, cs::kInk);

  const int bottom = y0 + gh + 1;
  for (const CspaceTick& t : cspaceTicks(slice, slice.across(), cell, kRoomAcross)) {
    const int x = x0 + t.offset;
    image.fillRect(x, bottom, x + 1, bottom + kTickLength, cs::kInk);
    font::drawText(image, x - font::textWidth(t.label) / 2, bottom + kTickLength + kGap, t.label,
                   cs::kInk);
  }
  for (const CspaceTick& t : cspaceTicks(slice, slice.down(), cell, kRoomDown)) {
    const int y = y0 + t.offset;
    image.fillRect(x0 - 1 - kTickLength, y, x0 - 1, y + 1, cs::kInk);
    font::drawText(image, x0 - 1 - kTickLength - kGap - font::textWidth(t.label),
                   y - font::kGlyphHeight / 2, t.label, cs::kInk);
  }
  const int name_y = bottom + kTickLength + kGap + font::kGlyphHeight + 5;
  font::drawText(image, x0 + (gw - font::textWidth(labels.across)) / 2, name_y, labels.across,
                 cs::kInk);
  font::drawTextUp(image, 4, y0 + (gh + font::textWidth(labels.down)) / 2, labels.down, cs::kInk);
  for (std::size_t i = 0; i < labels.title.size(); ++i) {
    font::drawText(image, 4, 4 + kLineHeight * static_cast<int>(i), labels.title[i], cs::kInk);
  }
  return image;
}

}  // namespace mpm::render
