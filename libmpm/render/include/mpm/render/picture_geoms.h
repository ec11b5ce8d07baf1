#pragma once
// The trace and the goal of a Picture as MuJoCo decor geoms added to an mjvScene, which is
// how MujocoRenderer draws them: a line between consecutive trace points (OpenGL lines,
// `line_pixels` wide whatever the distance), beads (small spheres) on the trace points, and
// for the goal a dot at its point and its tolerance region, a flat disc (an xy goal) or a
// ball (a position goal), translucent.
//
// A bead is hundreds of triangles, drawn twice when lights cast shadows: a long trace gets
// one every beadStride points (and one on its last), so a GIF frame costs about the same
// whatever the plan's length.

#include <cstddef>

#include "mpm/render/picture.h"

struct mjvScene_;
typedef struct mjvScene_ mjvScene;

namespace mpm::render {

/// Sizes in metres; a zero `bead_radius` draws no beads (the top view: lines only).
struct MarkerSizes {
  double line_pixels = style::kTraceWidthPixels;
  double bead_radius = 0.0;
  double goal_dot_radius = 0.0;
  double disc_thickness = 0.0;  ///< half the height of an xy goal's disc
};

/// At most this many beads, and one more on the trace's last point.
constexpr std::size_t kMaxBeads = 48;
/// Every how many trace points a bead goes: 1 up to kMaxBeads points.
std::size_t beadStride(std::size_t points);

/// Adds the geoms after those already in `scene`, as many as its maxgeom allows, in this
/// order: the trace's lines, its beads (on points 0, s, 2s, ... and the last, for s =
/// beadStride), the goal's region, the goal's dot. Returns how many it added.
int addPictureGeoms(const Picture& picture, const MarkerSizes& sizes, mjvScene* scene);

/// How many geoms addPictureGeoms adds at most, for sizing the scene.
int pictureGeomCount(const Picture& picture);

}  // namespace mpm::render
