// The shortcuts of geometry_3d.h against its exact distances: boxes in the plane that hold
// the primitives, apart() never parting geoms nearer than its gap, and rectangleDistance()
// stopping at a separating axis only where that clears `enough`.
#include "geometry_3d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace mpm::mujoco::geometry {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

Vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  const Vec3 v{normal(rng), normal(rng), normal(rng)};
  const double n = norm(v);
  return {v.x / n, v.y / n, v.z / n};
}

Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// A random rotation as MuJoCo writes it: row-major, the columns the frame's axes.
void randomFrame(std::mt19937& rng, double* mat) {
  const Vec3 x = randomUnit(rng);
  Vec3 y = cross(randomUnit(rng), x);
  const double n = norm(y);
  y = {y.x / n, y.y / n, y.z / n};
  const Vec3 z = cross(x, y);
  for (int r = 0; r < 3; ++r) {
    mat[3 * r + 0] = x[r];
    mat[3 * r + 1] = y[r];
    mat[3 * r + 2] = z[r];
  }
}

Vec3 fromFrame(const double* mat, Vec3 v) {
  return {mat[0] * v.x + mat[1] * v.y + mat[2] * v.z, mat[3] * v.x + mat[4] * v.y + mat[5] * v.z,
          mat[6] * v.x + mat[7] * v.y + mat[8] * v.z};
}

bool holds(const PlanarBounds& b, Vec3 p, double slack) {
  return p.x >= b.x0 - slack && p.x <= b.x1 + slack && p.y >= b.y0 - slack && p.y <= b.y1 + slack;
}

TEST(PlanarBounds, HoldCapsulesAndTheCylindersInThem) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 c{2 * u(rng), 2 * u(rng), 0.2 * u(rng)};
    const Vec3 axis = randomUnit(rng);
    const double half = trial % 5 == 0 ? 0.0 : unit(rng), radius = 0.01 + 0.3 * unit(rng);
    const PlanarBounds b = segmentBounds(c, axis, half, radius);
    for (int k = 0; k < 50; ++k) {
      const Vec3 on_axis = c + (half * u(rng)) * axis;
      // Any point within the radius of the axis (a capsule), and points of the cylinder
      // around it: perpendicular to the axis, the end discs included.
      const Vec3 ball = on_axis + (radius * unit(rng)) * randomUnit(rng);
      Vec3 side = cross(axis, randomUnit(rng));
      side = (radius / norm(side)) * side;
      const Vec3 rim = c + (k % 2 ? half : -half) * axis + side;
      EXPECT_TRUE(holds(b, ball, 1e-12)) << trial;
      EXPECT_TRUE(holds(b, rim, 1e-12)) << trial;
    }
    // Tight for the capsule: its extreme points lie on the box.
    const Vec3 end = c + (axis.x >= 0 ? half : -half) * axis;
    EXPECT_NEAR(b.x1, end.x + radius, 1e-12);
  }
}

TEST(PlanarBounds, HoldTheCornersOfABoxTightly) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    double mat[9];
    randomFrame(rng, mat);
    const Vec3 c{2 * u(rng), 2 * u(rng), 0.2 * u(rng)};
    const Vec3 size{0.01 + 0.3 * unit(rng), 0.01 + 0.3 * unit(rng), 0.01 + 0.3 * unit(rng)};
    const PlanarBounds b = boxBounds(c, mat, size);
    double x1 = -kInfinity, y0 = kInfinity;
    for (int bits = 0; bits < 8; ++bits) {
      const Vec3 local{bits & 1 ? size.x : -size.x, bits & 2 ? size.y : -size.y,
                       bits & 4 ? size.z : -size.z};
      const Vec3 corner = c + fromFrame(mat, local);
      EXPECT_TRUE(holds(b, corner, 1e-12)) << trial;
      x1 = std::max(x1, corner.x);
      y0 = std::min(y0, corner.y);
    }
    EXPECT_NEAR(b.x1, x1, 1e-12);
    EXPECT_NEAR(b.y0, y0, 1e-12);
  }
}

// Capsules against boxes, capsules and balls placed near each other: wherever the boxes
// are apart by more than the gap, so are the solids.
TEST(PlanarBounds, ApartOnlyWhereTheSolidsAreFartherThanTheGap) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  int apart_count = 0, near_count = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec3 c{0.8 * u(rng), 0.8 * u(rng), 0.1 * u(rng)};
    const Vec3 axis = randomUnit(rng);
    const double half = 0.5 * unit(rng), radius = 0.01 + 0.1 * unit(rng);
    const PlanarBounds capsule = segmentBounds(c, axis, half, radius);
    double distance;
    PlanarBounds other;
    const Vec3 oc{0.8 * u(rng), 0.8 * u(rng), 0.1 * u(rng)};
    switch (trial % 3) {
      case 0: {  // a box
        double mat[9];
        randomFrame(rng, mat);
        const Vec3 size{0.01 + 0.2 * unit(rng), 0.01 + 0.2 * unit(rng), 0.01 + 0.2 * unit(rng)};
        other = boxBounds(oc, mat, size);
        distance =
            std::sqrt(segmentBoxDistance2(toFrame(mat, c - oc), toFrame(mat, half * axis), size)) -
            radius;
        break;
      }
      case 1: {  // a capsule
        const Vec3 oaxis = randomUnit(rng);
        const double ohalf = 0.3 * unit(rng), oradius = 0.01 + 0.1 * unit(rng);
        other = segmentBounds(oc, oaxis, ohalf, oradius);
        distance = std::sqrt(segmentSegmentDistance2(c, half * axis, oc, ohalf * oaxis)) - radius -
                   oradius;
        break;
      }
      default: {  // a ball
        const double oradius = 0.01 + 0.3 * unit(rng);
        other = segmentBounds(oc, axis, 0.0, oradius);
        distance = std::sqrt(pointSegmentDistance2(oc, c, half * axis)) - radius - oradius;
        break;
      }
    }
    for (double gap : {0.0, 1e-6, 0.01, 0.1}) {
      if (!apart(capsule, other, gap)) continue;
      ++apart_count;
      near_count += distance < 2 * gap + 0.05;
      EXPECT_GT(distance, gap) << "trial " << trial << " gap " << gap;
    }
  }
  EXPECT_GT(apart_count, 10000);
  EXPECT_GT(near_count, 100);  // some were close calls
}

TEST(PlanarBounds, NeverApartWithNaNOrFromAPlane) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const PlanarBounds box{0.0, 1.0, 0.0, 1.0}, far{5.0, 6.0, 5.0, 6.0};
  const PlanarBounds plane{-kInfinity, kInfinity, -kInfinity, kInfinity};
  EXPECT_TRUE(apart(box, far, 0.1));
  EXPECT_FALSE(apart(box, plane, 0.1));
  EXPECT_FALSE(apart(plane, plane, 0.0));
  EXPECT_FALSE(apart(PlanarBounds{nan, nan, nan, nan}, far, 0.1));
  // The kinematics of a NaN angle put both coordinates at NaN.
  EXPECT_FALSE(apart(box, segmentBounds({nan, nan, 0.0}, {nan, nan, 0.0}, 0.5, 0.1), 0.1));
  // Along the other axis, finite bounds still part the boxes.
  EXPECT_TRUE(apart(box, PlanarBounds{nan, nan, 5.0, 6.0}, 0.1));
}

// Random pairs of rectangles, half of them a small random distance apart or deep (the
// other moved along the line between the centres), with `enough` at, below and above the
// full distance: below `enough` the answer is the full distance itself; at or past it, a
// lower bound of it that is at least `enough`.
TEST(RectangleDistance, StopsAtASeparatingAxisOnlyPastEnough) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  int stopped_short = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    auto random = [&] {
      const double angle = M_PI * u(rng);
      return Rectangle{u(rng),
                       u(rng),
                       std::cos(angle),
                       std::sin(angle),
                       0.01 + 0.5 * unit(rng),
                       0.01 + 0.1 * unit(rng)};
    };
    const Rectangle a = random();
    Rectangle b = random();
    double full = rectangleDistance(a, b);
    if (trial % 2 == 1) {
      // Slide b along the centres' line until it is about `target` away (or deep).
      const double target = (trial % 4 == 1 ? 1e-6 : 1e-3) * u(rng);
      const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
      if (len > 0.0) {
        for (int i = 0; i < 60 && std::abs(full - target) > 1e-12; ++i) {
          const double move = (target - full) * 0.9;
          b.x += move * dx / len;
          b.y += move * dy / len;
          full = rectangleDistance(a, b);
        }
      }
    }
    for (double enough : {-kInfinity, 0.0, 1e-6, full * (1 - 1e-9), full, full * (1 + 1e-9),
                          full + 1e-3, kInfinity}) {
      const double d = rectangleDistance(a, b, enough);
      if (d < enough) {
        EXPECT_EQ(d, full) << "trial " << trial;
      } else {
        EXPECT_LE(d, full + 1e-15) << "trial " << trial;
        stopped_short += d < full;
      }
      if (full <= 0.0) {
        EXPECT_EQ(d, full) << "trial " << trial;  // the depth is exact
      }
    }
  }
  EXPECT_GT(stopped_short, 1000);  // a corner nearer than the axis: the shortcut was taken
}

}  // namespace
}  // namespace mpm::mujoco::geometry
