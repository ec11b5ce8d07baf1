// One pair of the planar checker's model at a pose: MuJoCo's answer as far as rounding lets us
// tell, and the distance between the two geometries.
#include <mujoco/mujoco.h>

#include <cmath>

#include "geometry_3d.h"
#include "mpm/mujoco/planar_arm_checker.h"
#include "planar_model.h"
#include "planar_pose.h"
#include "primitive_contacts.h"

namespace mpm::mujoco {

using geometry::dot;
using geometry::norm;
using geometry::norm2;
using geometry::Vec3;
using planar::kInfinity;
using planar::vec;

contact::Verdict PlanarArmChecker::Model::test(Pose& pose, const Pair& pair) const {
  using contact::Verdict;
  const Geom& a = geoms[pair.a];
  const Geom& b = geoms[pair.b];
  const Vec3 ca = pose.geoms[pair.a].center, cb = pose.geoms[pair.b].center;
  const Vec3 &xa = pose.geoms[pair.a].axis, &xb = pose.geoms[pair.b].axis;
  // mj_collideGeoms' filters before the pair function: bounding spheres, and the distance
  // of the other geom's centre above a plane.
  bool filter_edge = false;
  if (pair.sphere_filter) {
    const double d2 = norm2(ca - cb);
    if (d2 > pair.filter_out2) return Verdict::kSeparate;
    filter_edge = d2 >= pair.filter_in2;
  }
  if (pair.plane_filter) {
    const double height = dot(cb - ca, xa);
    if (height > b.rbound + pair.tol.band) return Verdict::kSeparate;
    filter_edge = filter_edge || height >= b.rbound - pair.tol.band;
  }
  // A capsule's bounding sphere is loose: every contact MuJoCo reports is between points
  // of the two geoms, so a box or capsule whose bounding sphere stays clear of the
  // capsule's axis by its radius has none.
  if (pair.kind == Kind::kCapsuleBox || pair.kind == Kind::kCapsuleCapsule) {
    const double reach = a.size[0] + b.rbound + pair.tol.band;
    if (geometry::pointSegmentDistance2(cb, ca, a.size[1] * xa) > reach * reach) {
      return Verdict::kSeparate;
    }
  }
  Verdict v = Verdict::kUnsure;
  switch (pair.kind) {
    case Kind::kSphereSphere:
      v = contact::sphereSphere(ca, a.size[0], cb, b.size[0], pair.tol);
      break;
    case Kind::kSphereCapsule:
      v = contact::sphereCapsule(ca, a.size[0], cb, xb, b.size[1], b.size[0], pair.tol);
      break;
    case Kind::kCapsuleCapsule:
      v = contact::capsuleCapsule(ca, xa, a.size[1], a.size[0], cb, xb, b.size[1], b.size[0],
                                  pair.tol);
      break;
    case Kind::kSphereBox:
      v = contact::sphereBox(ca, a.size[0], cb, b.mat, vec(b.size), pair.tol);
      break;
    case Kind::kCapsuleBox:
      v = contact::capsuleBox(ca, xa, a.size[1], a.size[0], cb, b.mat, vec(b.size), pair.tol);
      break;
    case Kind::kPlaneSphere:
      v = contact::planeSphere(ca, xa, cb, b.size[0], pair.tol);
      break;
    case Kind::kPlaneCapsule:
      v = contact::planeCapsule(ca, xa, cb, xb, b.size[1], b.size[0], pair.tol);
      break;
    case Kind::kSphereCylinder:
      v = contact::sphereCylinder(ca, a.size[0], cb, xb, b.size[1], b.size[0], pair.tol);
      break;
    case Kind::kPlaneCylinder:
      v = contact::planeCylinder(ca, xa, cb, xb, b.size[1], b.size[0], pair.tol);
      break;
    case Kind::kCylinderCylinder:
      v = contact::cylinderCylinder(outline(pose, pair.a), outline(pose, pair.b), pair.tol);
      break;
    case Kind::kCylinderBox:
      v = contact::cylinderBox(outline(pose, pair.a), outline(pose, pair.b), pair.tol);
      break;
  }
  // A contact MuJoCo's filter might have dropped.
  return filter_edge && v == Verdict::kTouch ? Verdict::kUnsure : v;
}

double PlanarArmChecker::Model::distance(Pose& pose, const Pair& pair, double enough) const {
  const Geom& a = geoms[pair.a];
  const Geom& b = geoms[pair.b];
  const Vec3 ca = pose.geoms[pair.a].center, cb = pose.geoms[pair.b].center;
  const Vec3 &xa = pose.geoms[pair.a].axis, &xb = pose.geoms[pair.b].axis;
  switch (pair.kind) {
    case Kind::kSphereSphere:
      return norm(ca - cb) - a.size[0] - b.size[0];
    case Kind::kSphereCapsule:
      return std::sqrt(geometry::pointSegmentDistance2(ca, cb, b.size[1] * xb)) - a.size[0] -
             b.size[0];
    case Kind::kCapsuleCapsule:
      return std::sqrt(geometry::segmentSegmentDistance2(ca, a.size[1] * xa, cb, b.size[1] * xb)) -
             a.size[0] - b.size[0];
    case Kind::kSphereBox: {
      const Vec3 p = geometry::toFrame(b.mat, ca - cb);
      return norm(geometry::clampToBox(p, vec(b.size)) - p) - a.size[0];
    }
    case Kind::kCapsuleBox: {
      const Vec3 p = geometry::toFrame(b.mat, ca - cb);
      const Vec3 h = a.size[1] * geometry::toFrame(b.mat, xa);
      const Vec3 size = vec(b.size);
      const double gap = std::sqrt(geometry::segmentBoxGap2(p, h, size)) - a.size[0];
      if (gap >= enough) return gap;
      if (!geometry::segmentMeetsBox(p, h, size, enough + a.size[0])) return enough;
      return std::sqrt(geometry::segmentBoxDistance2(p, h, size)) - a.size[0];
    }
    case Kind::kPlaneSphere:
      return dot(cb - ca, xa) - b.size[0];
    case Kind::kPlaneCapsule: {
      const Vec3 h = b.size[1] * xb;
      const Vec3 n = xa;
      return std::min(dot(cb + h - ca, n), dot(cb - h - ca, n)) - b.size[0];
    }
    // The cylinder pairs' distances are exact (see primitive_contacts.h for the 2D ones).
    case Kind::kSphereCylinder:
      return geometry::pointCylinderDistance(ca, cb, xb, b.size[1], b.size[0]) - a.size[0];
    case Kind::kPlaneCylinder:
      return geometry::planeCylinderDistance(ca, xa, cb, xb, b.size[1], b.size[0]);
    case Kind::kCylinderCylinder:
    case Kind::kCylinderBox:
      return geometry::rectangleDistance(outline(pose, pair.a), outline(pose, pair.b));
  }
  return -kInfinity;
}

}  // namespace mpm::mujoco
