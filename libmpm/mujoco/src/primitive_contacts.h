#pragma once
// The contact conditions of MuJoCo 2.2.2's analytic pair functions (mjc_SphereSphere,
// mjc_SphereCapsule, mjc_CapsuleCapsule, mjc_PlaneSphere, mjc_PlaneCapsule in
// engine_collision_primitive.c; mjc_SphereBox in engine_collision_box.c), re-derived for
// margin 0: whether the function would return a contact for two geoms. Each follows
// MuJoCo's own construction of the points it tests (not the exact geometric distance),
// since that is what decides its answer: e.g. mjc_CapsuleCapsule switches to an endpoint
// scheme for nearly parallel axes.
//
// Capsules against boxes are the checkers' own condition, not mjc_CapsuleBox's: that
// function misses some capsules that cross a box with both ends outside, and both checkers
// add the exact geometry's contacts to MuJoCo's (collision_checker.h). Every sphere
// mjc_CapsuleBox tests is centred on the capsule's axis, so its contacts are among the
// geometry's, and the condition is the geometry's: no need to follow MuJoCo's procedure.
//
// Cylinders are another exception: MuJoCo 2.2.2 collides them with spheres, capsules, boxes
// and cylinders through mjc_Convex, libccd's MPR (engine_collision_convex.c), whose answer
// is the geometry's except near touching. Its portal refinement stops, reporting no
// contact, once the support point in the portal's direction gains less than
// opt.mpr_tolerance on the portal (it has no iteration limit: mpr_iterations bounds only
// the depth search after a contact is decided), and the origin then lies within that much
// of the boundary of the Minkowski difference: a missed contact is less than mpr_tolerance
// deep. Its other decisions compare with DBL_EPSILON; the loosest, a squared cross product
// |v0 x v1|^2 < DBL_EPSILON in portal discovery, reports a contact for a separation below
// sqrt(DBL_EPSILON) / |v0|, where |v0| (the distance between the geoms' centres) is at
// least the sum of their inradii near touching. So for these pairs the functions below
// compute the exact signed distance (or, for the 2D reductions, an exact decision with
// the distance to the boundary), and the caller's band covers those two (see
// convexBand()). Only mjc_PlaneCylinder is analytic, and exact.
//
// Our positions come from our own kinematics and differ from MuJoCo's by rounding, so a
// test answers kSeparate or kTouch only when that answer holds with `band` to spare in
// distance, and every discrete choice MuJoCo makes close to its threshold is followed both
// ways; anything else is kUnsure, and the caller asks MuJoCo itself.

#include <cstdint>

#include "geometry_3d.h"

namespace mpm::mujoco::contact {

using geometry::Vec3;

enum class Verdict : std::uint8_t { kSeparate, kTouch, kUnsure };

struct Tolerance {
  double band = 0.0;   ///< distance: answers nearer than this to MuJoCo's boundary are unsure
  double scale = 1.0;  ///< the model's length scale, for relative comparisons
};

/// MuJoCo reports a contact when its contact distance (`gap`, negative in penetration) is
/// <= margin = 0.
inline Verdict fromGap(double gap, const Tolerance& tol) {
  if (gap > tol.band) return Verdict::kSeparate;
  if (gap < -tol.band) return Verdict::kTouch;
  return Verdict::kUnsure;  // also NaN
}

/// A distance beyond which every test here answers kSeparate: the band plus far more than
/// the rounding of the distances they compute (~1e-15 of the scale). So a cheaper lower
/// bound on the distance that clears it (a separating axis, boxes around the geoms)
/// decides a pair as the whole test would.
inline double sureGap(const Tolerance& tol) { return tol.band + 1e-12 * tol.scale; }

/// Both verdicts if they agree, else unsure.
inline Verdict agree(Verdict a, Verdict b) { return a == b ? a : Verdict::kUnsure; }

// Capsules: centre, unit axis (the geom's z axis), half length, radius. Boxes: centre,
// MuJoCo's row-major orientation matrix, half extents. Planes: a point and the unit normal
// (the geom's z axis).

Verdict sphereSphere(Vec3 c1, double r1, Vec3 c2, double r2, const Tolerance& tol);
Verdict sphereCapsule(Vec3 c1, double r1, Vec3 c2, Vec3 axis2, double half2, double r2,
                      const Tolerance& tol);
Verdict capsuleCapsule(Vec3 c1, Vec3 axis1, double half1, double r1, Vec3 c2, Vec3 axis2,
                       double half2, double r2, const Tolerance& tol);
Verdict sphereBox(Vec3 c1, double r1, Vec3 box, const double* mat, Vec3 size, const Tolerance& tol);
/// The checkers' condition for a capsule and a box (see above): MuJoCo's contact or the
/// exact geometry's, that is the geometry's, geometry::capsuleBoxGap() <= 0.
Verdict capsuleBox(Vec3 c1, Vec3 axis1, double half1, double r1, Vec3 box, const double* mat,
                   Vec3 size, const Tolerance& tol);
/// The band a pair MuJoCo collides through libccd needs (see above): `inradius_sum` is the
/// sum of the radii of the largest balls inside the two geoms.
double convexBand(double mpr_tolerance, double inradius_sum);

// Cylinders: centre, unit axis, half length, radius.

/// mjc_Convex for a sphere and a cylinder: the exact signed distance.
Verdict sphereCylinder(Vec3 c1, double r1, Vec3 c2, Vec3 axis2, double half2, double r2,
                       const Tolerance& tol);
/// mjc_PlaneCylinder: the cylinder's lowest point against the plane.
Verdict planeCylinder(Vec3 p, Vec3 normal, Vec3 c, Vec3 axis, double half, double r,
                      const Tolerance& tol);
/// mjc_Convex for a cylinder with a horizontal axis and a box rotated about z only whose
/// height spans the cylinder's by more than the band above and below (the caller checks):
/// the two solids meet iff their outlines seen from above do (a point of the cylinder is in
/// the box iff it is in the box's vertical prism), at the same distance (moving a closest
/// point of the cylinder to the other's height stays in the box). A translation that
/// parts them is no shorter than the outlines' depth or the spans' excess, so a depth past
/// the band in 2D is one in 3D. The outlines are the cylinder's (cylinderShadow()) and the
/// box's.
Verdict cylinderBox(const geometry::Rectangle& cylinder, const geometry::Rectangle& box,
                    const Tolerance& tol);
/// mjc_Convex for two cylinders whose axes are horizontal at the same height: the solids
/// meet iff their sections by that plane (rectangles) do. A point of both lies at no
/// greater distance from either axis once moved to the plane (keeping x and y keeps where
/// it projects along each axis), so the sections share it; the sections' distance is the
/// solids' for the same reason. A depth of d in the plane is at least d - d^2 (1/r1 +
/// 1/r2) / 4 in space: the sections at half a vertical shift tau narrow by at most
/// tau^2 / r, so the band is required a little deeper. The sections are the cylinders'
/// outlines (cylinderShadow(): their half widths are the radii).
Verdict cylinderCylinder(const geometry::Rectangle& a, const geometry::Rectangle& b,
                         const Tolerance& tol);

/// The outline from above of a cylinder with a horizontal axis.
geometry::Rectangle cylinderShadow(Vec3 c, Vec3 axis, double half, double r);

Verdict planeSphere(Vec3 p, Vec3 normal, Vec3 c, double r, const Tolerance& tol);
Verdict planeCapsule(Vec3 p, Vec3 normal, Vec3 c, Vec3 axis, double half, double r,
                     const Tolerance& tol);

}  // namespace mpm::mujoco::contact
