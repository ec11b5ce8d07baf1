// The shortcuts of geometry_3d.h against its exact distances: rectangleDistance() stopping
// at a separating axis only where that clears `enough`.
#include "geometry_3d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace mpm::mujoco::geometry {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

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
