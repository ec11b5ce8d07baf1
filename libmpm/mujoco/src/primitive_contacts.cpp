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

// Follows every way a procedure of MuJoCo's could go when its decisions are made on
// numbers that ours only approximate: each decision whose quantity lies within a tolerance
// of its threshold is taken both ways, one run of the procedure per combination (depth-first
// over the tree of such decisions).
class Branches {
 public:
  /// Decides value > 0; within +-tol of 0, both ways on different runs.
  bool positive(double value, double tol) {
    if (value > tol) return true;
    if (value < -tol) return false;
    if (depth_ == kMaxDepth) {
      overflow_ = true;
      return value > 0;
    }
    if (depth_ == size_) {
      choice_[size_] = value > 0;
      flipped_[size_] = false;
      ++size_;
    }
    return choice_[depth_++];
  }
  /// Prepares the next run; false when every combination has run (or too many would).
  bool next() {
    depth_ = 0;
    while (size_ > 0 && flipped_[size_ - 1]) --size_;
    if (size_ == 0) return false;
    choice_[size_ - 1] = !choice_[size_ - 1];
    flipped_[size_ - 1] = true;
    if (++runs_ >= kMaxRuns) overflow_ = true;
    return !overflow_;
  }
  bool overflow() const { return overflow_; }

 private:
  static constexpr int kMaxDepth = 12;
  static constexpr int kMaxRuns = 64;
  bool choice_[kMaxDepth] = {}, flipped_[kMaxDepth] = {};
  int size_ = 0, depth_ = 0, runs_ = 1;
  bool overflow_ = false;
};

// Tolerances of the decisions in mjc_CapsuleBox, far above the rounding differences
// (~1e-15 relative) between our inputs and MuJoCo's.
constexpr double kDecisionTolerance = 1e-9;
// Except for the ranking of candidates: MuJoCo replaces its best candidate only by one
// smaller by mjMINVAL = 1e-15, so that exact ties (common on a lattice: symmetric poses)
// go to the first, and telling that apart needs the actual error (Tolerance::coord).

// The error of the difference of two squared distances up to `value`, computed from
// positions within `coord` of MuJoCo's.
double squaredError(double value, double coord) {
  return 4.0 * std::sqrt(std::max(value, 0.0)) * coord + 2.0 * coord * coord;
}

// One run of mjc_CapsuleBox, in the box frame: `pos` the capsule's centre, `axis` its unit
// axis, `h` its half axis. MuJoCo first picks the point of the axis nearest to the box
// among some candidates (ends of the axis over a face, points nearest to the edges), then
// maybe a second point from rules about the capsule's orientation to the box, and tests a
// sphere of the capsule's radius at each.
Verdict capsuleBoxRun(Vec3 pos, Vec3 axis, Vec3 h, double half, double r, Vec3 size,
                      const Tolerance& tol, Branches& br) {
  const double tol_len = kDecisionTolerance * tol.scale;
  const double coord = tol.coord;
  double best = 2.0 * (r + half + size.x + size.y + size.z);  // sic: a length
  double best_segment = 0.0, best_box = 0.0;
  int cltype = -4, clface = -1, clcorner = 0, cledge = 0;

  // An end of the axis with at most one coordinate outside the box.
  for (int i = -1; i <= 1; i += 2) {
    const Vec3 end = pos + static_cast<double>(i) * h;
    int outside = 0, face = -1;
    double value = 0.0;
    for (int k = 0; k < 3; ++k) {
      if (br.positive(-size[k] - end[k], tol_len) || br.positive(end[k] - size[k], tol_len)) {
        ++outside;
        face = k;
        const double excess = std::abs(end[k]) - size[k];
        value += excess * excess;
      }
    }
    if (outside > 1) continue;
    if (br.positive(best - value, squaredError(std::max(best, value), coord))) {
      best = value;
      best_segment = i;
      cltype = -2 + i;
      clface = face;
    }
  }
  // The point of the axis nearest to each edge (edge along axis j through corner bits).
  for (int j = 0; j < 3; ++j) {
    for (int bits = 0; bits < 8; ++bits) {
      if (bits & (1 << j)) continue;
      Vec3 mid;
      for (int k = 0; k < 3; ++k) mid[k] = (bits & (1 << k)) ? size[k] : -size[k];
      mid[j] = 0.0;
      const Vec3 dif = mid - pos;
      const double ma = size[j] * size[j];
      const double mb = -size[j] * h[j];
      const double mc = half * half;
      const double u = -size[j] * dif[j];
      const double v = dot(h, dif);
      const double det = ma * mc - mb * mb;
      if (!br.positive(std::abs(det) - kMinVal, kDeterminantError * ma * mc)) continue;
      if (det == 0.0) return Verdict::kUnsure;  // MuJoCo's det is not zero: cannot follow
      double x1 = (mc * u - mb * v) / det;      // along the edge
      double x2 = (ma * v - mb * u) / det;      // along the capsule
      const double t1 = kDecisionTolerance * (std::abs(mc * u) + std::abs(mb * v) + std::abs(det)) /
                        std::abs(det);
      double t2 = kDecisionTolerance * (std::abs(ma * v) + std::abs(mb * u) + std::abs(det)) /
                  std::abs(det);
      int s1 = 1, s2 = 1;  // 0 or 2: clamped to the lower or upper end; 1: inside
      if (br.positive(x1 - 1, t1)) {
        x1 = 1;
        s1 = 2;
        x2 = (v - mb) * (1 / mc);
        t2 = kDecisionTolerance * (std::abs(v) + std::abs(mb) + mc) / mc;
      } else if (br.positive(-1 - x1, t1)) {
        x1 = -1;
        s1 = 0;
        x2 = (v + mb) * (1 / mc);
        t2 = kDecisionTolerance * (std::abs(v) + std::abs(mb) + mc) / mc;
      }
      const double t3 = kDecisionTolerance * (std::abs(u) + std::abs(mb) + ma) / ma;
      if (br.positive(x2 - 1, t2)) {
        x2 = 1;
        s2 = 2;
        x1 = (u - mb) * (1 / ma);
        if (br.positive(x1 - 1, t3)) {
          x1 = 1, s1 = 2;
        } else if (br.positive(-1 - x1, t3)) {
          x1 = -1, s1 = 0;
        }
      } else if (br.positive(-1 - x2, t2)) {
        x2 = -1;
        s2 = 0;
        x1 = (u + mb) * (1 / ma);
        if (br.positive(x1 - 1, t3)) {
          x1 = 1, s1 = 2;
        } else if (br.positive(-1 - x1, t3)) {
          x1 = -1, s1 = 0;
        }
      }
      Vec3 d = mid - pos - x2 * h;
      d[j] += size[j] * x1;
      const double value = dot(d, d);
      if (br.positive((best - kMinVal) - value, squaredError(std::max(best, value), coord))) {
        best = value;
        best_segment = x2;
        best_box = x1;
        const int c = s1 * 3 + s2;
        clcorner = bits + (1 << j) * (c / 6);
        cledge = j;
        cltype = c;
      }
    }
  }
  if (cltype == -4) return Verdict::kSeparate;  // no candidate below the bound: no test

  auto sphereAt = [&](double t) {
    const Vec3 p = pos + t * h;
    return fromGap(norm(clampToBox(p, size) - p) - r, tol);
  };
  // A contact either way: the second point cannot take it back.
  const Verdict first = sphereAt(best_segment);
  if (first == Verdict::kTouch) return first;

  // The second point. Which way the axis points, octant by octant (decided only now, as
  // the components of a capsule lying in a face's plane are zero up to rounding).
  int axisdir = 0;
  for (int k = 0; k < 3; ++k) {
    if (br.positive(h[k], kDecisionTolerance * half)) axisdir += 1 << k;
  }
  double second = -4;
  if (cltype >= 0 && cltype / 3 != 1) {
    // Nearest to a corner of the box.
    int c1 = axisdir ^ clcorner;
    if (c1 != 0 && c1 != 7) {
      double mul, de, dp;
      if (c1 == 1 || c1 == 2 || c1 == 4) {
        mul = 1;
        de = 1 - best_segment;
        dp = 1 + best_segment;
      } else {
        mul = -1;
        c1 = 7 - c1;
        dp = 1 - best_segment;
        de = 1 + best_segment;
      }
      const int ax = c1 == 1 ? 0 : c1 == 2 ? 1 : 2;
      const int ax1 = (ax + 1) % 3, ax2 = (ax + 2) % 3;
      if (br.positive(axis[ax] * axis[ax] - 0.5, kDecisionTolerance)) {
        // Along the box's edge.
        second = std::min(de, 2 * size[ax] / std::abs(h[ax]));
        second *= mul;
      } else {
        // Along a face of the box.
        second = std::min({dp, 2 * size[ax1] / std::abs(h[ax1]), 2 * size[ax2] / std::abs(h[ax2])});
        second *= -mul;
      }
    }
  } else if (cltype >= 0) {
    // Nearest to the inside of an edge: a T (no second point) or an X configuration.
    int c1 = (axisdir ^ clcorner) & (7 - (1 << cledge));
    if (c1 == 1 || c1 == 2 || c1 == 4) {
      const int ax = cledge;
      int ax1 = (ax + 1) % 3, ax2 = (ax + 2) % 3;
      if (br.positive(std::abs(axis[ax1]) - std::abs(axis[ax2]), kDecisionTolerance)) ax1 = ax2;
      ax2 = 3 - ax - ax1;
      double mul;
      if (c1 & (1 << ax2)) {
        mul = 1;
        second = 1 - best_segment;
      } else {
        mul = -1;
        second = 1 + best_segment;
      }
      second = std::min(second, 2 * size[ax2] / std::abs(h[ax2]));
      const double e2 = (((axisdir >> ax) & 1) == ((c1 >> ax2) & 1)) ? 1 - best_box : 1 + best_box;
      second = std::min(second, size[ax] * e2 / std::abs(h[ax]));
      second *= mul;
    }
  } else if (clface != -1) {
    // An end over a face: the farthest point of the axis still above that face.
    const double mul = cltype == -3 ? 1 : -1;
    second = 2;
    const Vec3 end = pos - mul * h;
    for (int i = 0; i < 3; ++i) {
      if (i == clface) continue;
      for (double side : {size[i], -size[i]}) {
        const double num = side - end[i];
        if (std::abs(h[i]) <= 1e-12 * half) {
          if (std::abs(num) > tol_len) continue;  // |num / h| is huge either way: no effect
          return Verdict::kUnsure;                // 0 / 0 in effect: cannot follow
        }
        const double sign = (h[i] > 0 ? 1.0 : -1.0) * mul;
        if (br.positive(sign * num, tol_len))
          second = std::min(second, std::max(0.0, num / h[i] * mul));
      }
    }
    second *= mul;
  }

  if (second <= -3) return first;
  const Verdict other = sphereAt(best_segment + second);
  if (other == Verdict::kTouch) return other;
  return first == Verdict::kUnsure || other == Verdict::kUnsure ? Verdict::kUnsure
                                                                : Verdict::kSeparate;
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
  const Vec3 pos = geometry::toFrame(mat, c1 - box);
  const Vec3 h = half1 * geometry::toFrame(mat, axis1);  // as MuJoCo: rotated, then scaled

  // Every sphere mjc_CapsuleBox tests is centred on the capsule's axis, so a segment
  // farther than r1 from the box has no contact whatever points it picks. Cheap first.
  if (!geometry::segmentMeetsBox(pos, h, size, r1 + tol.band)) return Verdict::kSeparate;
  const double distance = std::sqrt(geometry::segmentBoxDistance2(pos, h, size));
  if (distance - r1 > tol.band) return Verdict::kSeparate;

  // An end inside the box: MuJoCo's best candidate (at distance 0) touches.
  const double inside = 1e-9 * tol.scale;
  for (const Vec3& end : {pos + h, pos - h}) {
    if (std::abs(end.x) < size.x - inside && std::abs(end.y) < size.y - inside &&
        std::abs(end.z) < size.z - inside) {
      return Verdict::kTouch;
    }
  }
  // Near or in contact: what MuJoCo's procedure answers, along every way it could go.
  const Vec3 axis = geometry::toFrame(mat, axis1);
  Branches br;
  const Verdict verdict = capsuleBoxRun(pos, axis, h, half1, r1, size, tol, br);
  if (verdict == Verdict::kUnsure) return verdict;
  while (br.next()) {
    if (capsuleBoxRun(pos, axis, h, half1, r1, size, tol, br) != verdict) return Verdict::kUnsure;
  }
  return br.overflow() ? Verdict::kUnsure : verdict;
}

Verdict capsuleBoxGeometry(Vec3 c1, Vec3 axis1, double half1, double r1, Vec3 box,
                           const double* mat, Vec3 size, const Tolerance& tol) {
  const Vec3 pos = geometry::toFrame(mat, c1 - box);
  const Vec3 h = half1 * geometry::toFrame(mat, axis1);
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
