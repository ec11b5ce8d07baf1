#include "primitive_contacts.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mpm::mujoco::contact {
namespace {

using geometry::clampToBox;
using geometry::dot;
using geometry::norm;

// MuJoCo's mjMINVAL: below it a determinant counts as zero.
constexpr double kMinVal = 1e-15;
// How far a determinant of ours may be from MuJoCo's, relative to the products it is the
// difference of (rounding, and our unit axes' ~1e-16 differences from MuJoCo's). Small
// enough that exactly parallel axes (det 0) are told from mjMINVAL at the arms' scale.
constexpr double kDeterminantError = 2e-14;

// Whether MuJoCo, computing `det` from its own (slightly different) positions, could fall
// on the other side of |det| >= kMinVal. `magnitude` is the size of the products det is
// the difference of.
bool nearMinVal(double det, double magnitude) {
  return std::abs(std::abs(det) - kMinVal) <= kDeterminantError * magnitude;
}

double clampUnit(double x) { return std::clamp(x, -1.0, 1.0); }

// mjc_CapsuleCapsule for non-parallel axes: the unconstrained closest points of the two
// lines, then each parameter clamped to its segment in turn.
double capsuleGapGeneral(Vec3 c1, Vec3 h1, double r1, Vec3 c2, Vec3 h2, double r2, double ma,
                         double mb, double mc, double u, double v, double det) {
  double x1 = (mc * u - mb * v) / det;
  double x2 = (ma * v - mb * u) / det;
  if (x1 > 1) {
    x1 = 1;
    x2 = (v - mb) / mc;
  } else if (x1 < -1) {
    x1 = -1;
    x2 = (v + mb) / mc;
  }
  if (x2 > 1) {
    x2 = 1;
    x1 = clampUnit((u - mb) / ma);
  } else if (x2 < -1) {
    x2 = -1;
    x1 = clampUnit((u + mb) / ma);
  }
  return norm((c1 + x1 * h1) - (c2 + x2 * h2)) - r1 - r2;
}

// mjc_CapsuleCapsule for (nearly) parallel axes: each end of one axis against its clamped
// projection on the other; a contact if any of the four sphere pairs touches.
double capsuleGapParallel(Vec3 c1, Vec3 h1, double r1, Vec3 c2, Vec3 h2, double r2, double ma,
                          double mb, double mc, double u, double v) {
  const double gaps[4] = {
      norm((c1 + h1) - (c2 + clampUnit((v - mb) / mc) * h2)),
      norm((c1 - h1) - (c2 + clampUnit((v + mb) / mc) * h2)),
      norm((c1 + clampUnit((u - mb) / ma) * h1) - (c2 + h2)),
      norm((c1 + clampUnit((u + mb) / ma) * h1) - (c2 - h2)),
  };
  return *std::min_element(gaps, gaps + 4) - r1 - r2;
}

}  // namespace

Verdict sphereSphere(Vec3 c1, double r1, Vec3 c2, double r2, const Tolerance& tol) {
  return fromGap(norm(c1 - c2) - r1 - r2, tol);
}

Verdict sphereCapsule(Vec3 c1, double r1, Vec3 c2, Vec3 axis2, double half2, double r2,
                      const Tolerance& tol) {
  const Vec3 h = half2 * axis2;
  const double x = clampUnit(dot(h, c1 - c2) / dot(h, h));
  return fromGap(norm(c1 - (c2 + x * h)) - r1 - r2, tol);
}

Verdict capsuleCapsule(Vec3 c1, Vec3 axis1, double half1, double r1, Vec3 c2, Vec3 axis2,
                       double half2, double r2, const Tolerance& tol) {
  const Vec3 h1 = half1 * axis1, h2 = half2 * axis2, dif = c1 - c2;
  const double ma = dot(h1, h1), mb = -dot(h1, h2), mc = dot(h2, h2);
  const double u = -dot(h1, dif), v = dot(h2, dif);
  const double det = ma * mc - mb * mb;
  auto general = [&] {
    return fromGap(capsuleGapGeneral(c1, h1, r1, c2, h2, r2, ma, mb, mc, u, v, det), tol);
  };
  auto parallel = [&] {
    return fromGap(capsuleGapParallel(c1, h1, r1, c2, h2, r2, ma, mb, mc, u, v), tol);
  };
  if (nearMinVal(det, ma * mc)) return det != 0.0 ? agree(general(), parallel()) : parallel();
  return std::abs(det) >= kMinVal ? general() : parallel();
}

Verdict sphereBox(Vec3 c1, double r1, Vec3 box, const double* mat, Vec3 size,
                  const Tolerance& tol) {
  const Vec3 p = geometry::toFrame(mat, c1 - box);
  return fromGap(norm(clampToBox(p, size) - p) - r1, tol);
}

Verdict capsuleBox(Vec3 c1, Vec3 axis1, double half1, double r1, Vec3 box, const double* mat,
                   Vec3 size, const Tolerance& tol) {
  // geometry::capsuleBoxGap(), after a cheaper test that is enough for most pairs.
  const Vec3 pos = geometry::toFrame(mat, c1 - box);
  const Vec3 h = half1 * geometry::toFrame(mat, axis1);  // as MuJoCo: rotated, then scaled
  if (!geometry::segmentMeetsBox(pos, h, size, r1 + tol.band)) return Verdict::kSeparate;
  return fromGap(std::sqrt(geometry::segmentBoxDistance2(pos, h, size)) - r1, tol);
}

double convexBand(double mpr_tolerance, double inradius_sum) {
  // Twice each bound: libccd's own roundings (~1e-16 of the extent) are far below either.
  const double discovery = std::sqrt(std::numeric_limits<double>::epsilon()) / inradius_sum;
  return 2.0 * std::max(mpr_tolerance, 0.0) + 2.0 * discovery;
}

Verdict sphereCylinder(Vec3 c1, double r1, Vec3 c2, Vec3 axis2, double half2, double r2,
                       const Tolerance& tol) {
  return fromGap(geometry::pointCylinderDistance(c1, c2, axis2, half2, r2) - r1, tol);
}

Verdict planeCylinder(Vec3 p, Vec3 normal, Vec3 c, Vec3 axis, double half, double r,
                      const Tolerance& tol) {
  return fromGap(geometry::planeCylinderDistance(p, normal, c, axis, half, r), tol);
}

geometry::Rectangle cylinderShadow(Vec3 c, Vec3 axis, double half, double r) {
  const double length = std::hypot(axis.x, axis.y);  // 1 up to the caller's tilt tolerance
  return {c.x, c.y, axis.x / length, axis.y / length, half, r};
}

Verdict cylinderBox(const geometry::Rectangle& cylinder, const geometry::Rectangle& box,
                    const Tolerance& tol) {
  return fromGap(geometry::rectangleDistance(cylinder, box, sureGap(tol)), tol);
}

Verdict cylinderCylinder(const geometry::Rectangle& a, const geometry::Rectangle& b,
                         const Tolerance& tol) {
  const double d = geometry::rectangleDistance(a, b, sureGap(tol));
  if (d > tol.band) return Verdict::kSeparate;
  const double deep = tol.band + tol.band * tol.band * (1.0 / a.hv + 1.0 / b.hv) / 4.0;
  if (d < -deep) return Verdict::kTouch;
  return Verdict::kUnsure;  // also NaN
}

Verdict planeSphere(Vec3 p, Vec3 normal, Vec3 c, double r, const Tolerance& tol) {
  return fromGap(dot(c - p, normal) - r, tol);
}

Verdict planeCapsule(Vec3 p, Vec3 normal, Vec3 c, Vec3 axis, double half, double r,
                     const Tolerance& tol) {
  const Vec3 h = half * axis;
  return fromGap(std::min(dot((c + h) - p, normal), dot((c - h) - p, normal)) - r, tol);
}

}  // namespace mpm::mujoco::contact
