#pragma once
// Small 3D vector algebra and exact distances between the convex primitives the planar
// checker handles, for its clearance bounds and pre-filters. Segments are written the way
// MuJoCo writes capsules: a centre c and a half axis h, the points c + t h for t in [-1, 1].
// Boxes are centred at the origin of their own frame with half extents `size`. Frames are
// MuJoCo's row-major 3x3 matrices whose columns are the frame's axes in world coordinates.

#include <algorithm>
#include <cmath>
#include <limits>

namespace mpm::mujoco::geometry {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
  double operator[](int i) const { return i == 0 ? x : i == 1 ? y : z; }
  double& operator[](int i) { return i == 0 ? x : i == 1 ? y : z; }
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm2(Vec3 a) { return dot(a, a); }
inline double norm(Vec3 a) { return std::sqrt(dot(a, a)); }

/// `v` (world) in the frame of `mat`: mat^T v.
inline Vec3 toFrame(const double* mat, Vec3 v) {
  return {mat[0] * v.x + mat[3] * v.y + mat[6] * v.z, mat[1] * v.x + mat[4] * v.y + mat[7] * v.z,
          mat[2] * v.x + mat[5] * v.y + mat[8] * v.z};
}

/// The point of the box nearest to `p` (both in the box frame).
inline Vec3 clampToBox(Vec3 p, Vec3 size) {
  return {std::clamp(p.x, -size.x, size.x), std::clamp(p.y, -size.y, size.y),
          std::clamp(p.z, -size.z, size.z)};
}

inline double pointSegmentDistance2(Vec3 p, Vec3 c, Vec3 h) {
  const double hh = norm2(h);
  const double t = hh > 0.0 ? std::clamp(dot(p - c, h) / hh, -1.0, 1.0) : 0.0;
  return norm2(p - (c + t * h));
}

/// Squared distance between two segments (closest points by clamping the unconstrained
/// minimiser one parameter at a time, which is exact for a convex quadratic on a square).
double segmentSegmentDistance2(Vec3 c1, Vec3 h1, Vec3 c2, Vec3 h2);

/// Squared distance from the segment c + t h, t in [-1, 1], to the box [-size, size]:
/// the squared distance to a box is a convex piecewise quadratic along the segment, with
/// pieces between the parameters where a coordinate crosses a face plane, so minimising
/// each piece exactly gives the exact minimum.
double segmentBoxDistance2(Vec3 c, Vec3 h, Vec3 size);

/// The gap between a capsule (centre c, unit axis, half length, radius) and a box (centre,
/// frame `mat`, half extents), in world coordinates: the distance from the capsule's axis
/// to the box, less the radius. Negative in penetration, and then only down to -radius
/// (where the axis meets the box): a sign and a lower bound on the depth.
double capsuleBoxGap(Vec3 c, Vec3 axis, double half, double radius, Vec3 box, const double* mat,
                     Vec3 size);

/// A cheap lower bound for segmentBoxDistance2: the squared gap between the box and the
/// segment's axis-aligned bounding box.
inline double segmentBoxGap2(Vec3 c, Vec3 h, Vec3 size) {
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double gap = std::abs(c[k]) - std::abs(h[k]) - size[k];
    if (gap > 0.0) sum += gap * gap;
  }
  return sum;
}

/// Whether the segment meets the box grown by `grow` on every side (a box that holds every
/// point within `grow` of the box: if not, the segment is farther than that).
inline bool segmentMeetsBox(Vec3 c, Vec3 h, Vec3 size, double grow) {
  double lo = -1.0, hi = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double e = size[k] + grow;
    if (h[k] == 0.0) {
      if (std::abs(c[k]) > e) return false;
      continue;
    }
    const double t1 = (-e - c[k]) / h[k], t2 = (e - c[k]) / h[k];
    lo = std::max(lo, std::min(t1, t2));
    hi = std::min(hi, std::max(t1, t2));
    if (lo > hi) return false;
  }
  return true;
}

/// Signed distance from `p` to the solid cylinder of centre c, unit axis `axis`, half
/// length `half` and radius `radius`: the distance outside, minus the depth inside.
inline double pointCylinderDistance(Vec3 p, Vec3 c, Vec3 axis, double half, double radius) {
  const Vec3 d = p - c;
  const double along = dot(d, axis);
  const double radial = std::sqrt(std::max(norm2(d) - along * along, 0.0)) - radius;
  const double axial = std::abs(along) - half;
  if (radial <= 0.0 && axial <= 0.0) return std::max(radial, axial);
  return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
}

/// Signed distance from the plane through p with unit normal `normal` to the solid
/// cylinder: the height of its lowest point.
inline double planeCylinderDistance(Vec3 p, Vec3 normal, Vec3 c, Vec3 axis, double half,
                                    double radius) {
  const double along = dot(normal, axis);
  return dot(c - p, normal) - half * std::abs(along) -
         radius * std::sqrt(std::max(1.0 - along * along, 0.0));
}

/// A box in the xy plane, [x0, x1] x [y0, y1] (infinite for geoms without bounds).
struct PlanarBounds {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
};

/// The xy box of the points within `radius` of the segment c + t half axis, t in [-1, 1]
/// (`axis` a unit vector; half 0 for a ball): the box of a sphere or capsule, and one that
/// holds a cylinder (its end discs reach at most its radius from the axis).
inline PlanarBounds segmentBounds(Vec3 c, Vec3 axis, double half, double radius) {
  const double ex = std::abs(axis.x) * half + radius, ey = std::abs(axis.y) * half + radius;
  return {c.x - ex, c.x + ex, c.y - ey, c.y + ey};
}

/// The xy box of the box centred at c with frame `mat` and half extents `size`.
inline PlanarBounds boxBounds(Vec3 c, const double* mat, Vec3 size) {
  const double ex =
      std::abs(mat[0]) * size.x + std::abs(mat[1]) * size.y + std::abs(mat[2]) * size.z;
  const double ey =
      std::abs(mat[3]) * size.x + std::abs(mat[4]) * size.y + std::abs(mat[5]) * size.z;
  return {c.x - ex, c.x + ex, c.y - ey, c.y + ey};
}

/// Whether the two boxes are more than `gap` apart along x or along y, so that any solids
/// inside them are too (the distance of two sets is at least their gap along any axis).
/// NaN bounds part nothing (its comparisons are false).
inline bool apart(const PlanarBounds& a, const PlanarBounds& b, double gap) {
  return a.x0 - b.x1 > gap || b.x0 - a.x1 > gap || a.y0 - b.y1 > gap || b.y0 - a.y1 > gap;
}

/// A rectangle in the xy plane: centre, unit direction u of its first side (v = u turned by
/// 90 degrees), half extents along u and v.
struct Rectangle {
  double x = 0.0, y = 0.0;
  double ux = 1.0, uy = 0.0;
  double hu = 0.0, hv = 0.0;
};

/// Signed distance between two rectangles: their distance when apart, minus the
/// penetration depth (the shortest translation that parts them) when they overlap. Convex
/// polygons are apart iff some edge normal separates them, and when they overlap the
/// shortest parting translation is along an edge normal, so the four edge normals decide
/// the sign and the depth; the distance of apart rectangles is that of a corner of one
/// to the other. The gap along a separating normal is a lower bound of that distance: if
/// it is at least `enough`, it is returned instead (the corners cost twice the normals).
double rectangleDistance(const Rectangle& a, const Rectangle& b,
                         double enough = std::numeric_limits<double>::infinity());

}  // namespace mpm::mujoco::geometry
