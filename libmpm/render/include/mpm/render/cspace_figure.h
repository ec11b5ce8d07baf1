#pragma once
// A configuration-space picture as a figure: drawCspace's cells framed, with the joints'
// names along the axes, angle ticks labelled in multiples of pi, and title lines above
// (which two joints, and where a slice holds the others), in the built-in bitmap font.

#include <string>
#include <vector>

#include "mpm/render/cspace.h"

namespace mpm::render {

struct CspaceLabels {
  std::vector<std::string> title;  ///< at most cspace_style::kTitleLines lines
  std::string across, down;        ///< the axis names
};

namespace cspace_style {
constexpr Rgb kInk{0, 0, 0};
constexpr int kTitleLines = 2;
/// Where the cells are: their top-left pixel is (kMarginLeft, kMarginTop).
constexpr int kMarginLeft = 56;
constexpr int kMarginTop = 8 + 10 * kTitleLines;
constexpr int kMarginRight = 12;
constexpr int kMarginBottom = 34;
}  // namespace cspace_style

/// A tick on one axis: the joint's angle, where it is along the axis (pixels from the
/// cells' first pixel), and its label.
struct CspaceTick {
  double radians = 0.0;
  int offset = 0;
  std::string label;
};

/// The labelled ticks of `joint`'s axis: multiples of pi/2 (every second or fourth one when
/// cells are too small for all labels to fit in `room` pixels apart), or the two ends of a
/// joint range too short to hold two of them.
std::vector<CspaceTick> cspaceTicks(const CspaceSlice& slice, std::size_t joint, int cell,
                                    int room);

/// The figure: kMarginLeft + cells + kMarginRight wide (wider if a title line needs it),
/// kMarginTop + cells + kMarginBottom tall. Throws std::invalid_argument if cell < 1 or the
/// title has too many lines.
Image drawCspaceFigure(const CspaceSlice& slice, const std::vector<CspacePath>& paths, int cell,
                       const CspaceLabels& labels);

}  // namespace mpm::render
