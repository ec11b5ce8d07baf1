#include "mpm/render/picture_geoms.h"

#include <mujoco/mujoco.h>

#include <algorithm>

namespace mpm::render {
namespace {

mjvGeom* nextGeom(mjvScene* scene) {
  return scene->ngeom < scene->maxgeom ? &scene->geoms[scene->ngeom++] : nullptr;
}

mjvGeom* addGeom(mjvScene* scene, int type, const mjtNum size[3], const Point3& at, const Rgba& c,
                 double opacity) {
  mjvGeom* g = nextGeom(scene);
  if (!g) return nullptr;
  const mjtNum identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const mjtNum pos[3] = {at[0], at[1], at[2]};
  const float rgba[4] = {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b),
                         static_cast<float>(c.a * opacity)};
  mjv_initGeom(g, type, size, pos, identity, rgba);
  g->category = mjCAT_DECOR;
  return g;
}

// Trace points [begin, end) joined by lines.
void addLines(const std::vector<Point3>& trace, std::size_t begin, std::size_t end, double width,
              double opacity, mjvScene* scene) {
  const mjtNum size[3] = {width, width, width};
  for (std::size_t i = begin; i + 1 < end; ++i) {
    mjvGeom* g = addGeom(scene, mjGEOM_LINE, size, trace[i], style::kTrace, opacity);
    if (!g) return;
    const Point3 &a = trace[i], &b = trace[i + 1];
    mjv_makeConnector(g, mjGEOM_LINE, width, a[0], a[1], a[2], b[0], b[1], b[2]);
  }
}

}  // namespace

std::size_t beadStride(std::size_t points) {
  return std::max<std::size_t>(1, (points + kMaxBeads - 1) / kMaxBeads);
}

int pictureGeomCount(const Picture& picture) {
  return 2 * static_cast<int>(picture.trace.size()) + 2;
}

int addPictureGeoms(const Picture& picture, const MarkerSizes& sizes, mjvScene* scene) {
  const int before = scene->ngeom;
  const auto& trace = picture.trace;
  if (!trace.empty()) {
    // Past trace_done, the part of the plan an animation has not reached yet: faded.
    const std::size_t split = std::min(picture.trace_done, trace.size() - 1);
    addLines(trace, 0, split + 1, sizes.line_pixels, 1.0, scene);
    addLines(trace, split, trace.size(), sizes.line_pixels, style::kFadedOpacity, scene);
    if (sizes.bead_radius > 0.0) {
      const mjtNum size[3] = {sizes.bead_radius, sizes.bead_radius, sizes.bead_radius};
      const std::size_t stride = beadStride(trace.size());
      for (std::size_t i = 0; i < trace.size(); ++i) {
        if (i % stride != 0 && i + 1 != trace.size()) continue;
        addGeom(scene, mjGEOM_SPHERE, size, trace[i], style::kTrace,
                i <= split ? 1.0 : style::kFadedOpacity);
      }
    }
  }
  if (const auto& goal = picture.goal) {
    const double r = goal->radius;
    if (r > 0.0) {
      const bool disc = goal->shape == GoalMarker::Shape::kDisc;
      // mjv_initGeom reads a cylinder's size as MJCF does: radius, half-height.
      const mjtNum size[3] = {r, disc ? sizes.disc_thickness : r, r};
      addGeom(scene, disc ? mjGEOM_CYLINDER : mjGEOM_SPHERE, size, goal->point, style::kGoal,
              style::kGoalRegionAlpha);
    }
    const double dot = sizes.goal_dot_radius;
    const mjtNum size[3] = {dot, dot, dot};
    addGeom(scene, mjGEOM_SPHERE, size, goal->point, style::kGoal, 1.0);
  }
  return scene->ngeom - before;
}

}  // namespace mpm::render
