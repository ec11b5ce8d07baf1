#include "geometry_3d.h"

#include <utility>

namespace mpm::mujoco::geometry {

double segmentSegmentDistance2(Vec3 c1, Vec3 h1, Vec3 c2, Vec3 h2) {
  // On [0, 1]: p1 + s d1 and p2 + t d2 (Ericson, Real-Time Collision Detection, 5.1.9).
  const Vec3 p1 = c1 - h1, d1 = 2.0 * h1;
  const Vec3 p2 = c2 - h2, d2 = 2.0 * h2;
  const Vec3 r = p1 - p2;
  const double a = norm2(d1), e = norm2(d2), f = dot(d2, r);
  double s = 0.0, t = 0.0;
  if (a <= 0.0 && e <= 0.0) {
    // two points
  } else if (a <= 0.0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = dot(d1, r);
    if (e <= 0.0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = dot(d1, d2);
      const double denom = a * e - b * b;
      // Parallel segments: any s is a minimiser of the line distance; start from 0.
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return norm2((p1 + s * d1) - (p2 + t * d2));
}

double segmentBoxDistance2(Vec3 c, Vec3 h, Vec3 size) {
  // Breakpoints: where a coordinate of c + t h crosses +-size.
  double ts[8];
  int n = 0;
  ts[n++] = -1.0;
  for (int k = 0; k < 3; ++k) {
    if (h[k] == 0.0) continue;
    for (double side : {-size[k], size[k]}) {
      const double t = (side - c[k]) / h[k];
      if (t > -1.0 && t < 1.0) ts[n++] = t;
    }
  }
  ts[n++] = 1.0;
  for (int i = 1; i < n; ++i) {  // at most 8: insertion sort
    for (int k = i; k > 0 && ts[k] < ts[k - 1]; --k) std::swap(ts[k], ts[k - 1]);
  }
  double best = norm2(c - h - clampToBox(c - h, size));
  for (int i = 0; i + 1 < n; ++i) {
    const double lo = ts[i], hi = ts[i + 1];
    if (!(hi > lo)) continue;
    // On this piece every coordinate stays below, inside or above its slab: the squared
    // distance is sum (a_k + b_k t)^2 over the coordinates outside.
    const double mid = 0.5 * (lo + hi);
    double aa = 0.0, ab = 0.0;
    Vec3 a, b;
    for (int k = 0; k < 3; ++k) {
      const double x = c[k] + mid * h[k];
      if (x > size[k]) {
        a[k] = c[k] - size[k];
      } else if (x < -size[k]) {
        a[k] = c[k] + size[k];
      } else {
        continue;
      }
      b[k] = h[k];
      aa += b[k] * b[k];
      ab += a[k] * b[k];
    }
    const double t = aa > 0.0 ? std::clamp(-ab / aa, lo, hi) : lo;
    best = std::min(best, norm2(a + t * b));
  }
  return best;
}

double capsuleBoxGap(Vec3 c, Vec3 axis, double half, double radius, Vec3 box, const double* mat,
                     Vec3 size) {
  const Vec3 p = toFrame(mat, c - box);
  const Vec3 h = half * toFrame(mat, axis);  // as MuJoCo: rotated, then scaled
  return std::sqrt(segmentBoxDistance2(p, h, size)) - radius;
}

namespace {

// How far the rectangle reaches along the unit direction (nx, ny) from its centre.
double reachAlong(const Rectangle& r, double nx, double ny) {
  return r.hu * std::abs(r.ux * nx + r.uy * ny) + r.hv * std::abs(r.ux * ny - r.uy * nx);
}

// The largest gap between the projections of a and b on a's two edge normals.
double separation(const Rectangle& a, const Rectangle& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double gap_u = std::abs(dx * a.ux + dy * a.uy) - a.hu - reachAlong(b, a.ux, a.uy);
  const double gap_v = std::abs(dy * a.ux - dx * a.uy) - a.hv - reachAlong(b, -a.uy, a.ux);
  return std::max(gap_u, gap_v);
}

// Squared distance from b's corners to a (the corners in a's frame, clamped to a).
double cornerDistance2(const Rectangle& a, const Rectangle& b) {
  double best = std::numeric_limits<double>::infinity();
  for (double su : {-1.0, 1.0}) {
    for (double sv : {-1.0, 1.0}) {
      const double px = b.x + su * b.hu * b.ux - sv * b.hv * b.uy - a.x;
      const double py = b.y + su * b.hu * b.uy + sv * b.hv * b.ux - a.y;
      const double u = px * a.ux + py * a.uy, v = py * a.ux - px * a.uy;
      const double du = std::max(std::abs(u) - a.hu, 0.0), dv = std::max(std::abs(v) - a.hv, 0.0);
      best = std::min(best, du * du + dv * dv);
    }
  }
  return best;
}

}  // namespace

double rectangleDistance(const Rectangle& a, const Rectangle& b, double enough) {
  const double sat = std::max(separation(a, b), separation(b, a));
  if (sat <= 0.0 || sat >= enough) return sat;
  return std::sqrt(std::min(cornerDistance2(a, b), cornerDistance2(b, a)));
}

}  // namespace mpm::mujoco::geometry
