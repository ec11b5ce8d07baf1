// The cylinder verdicts of primitive_contacts.h, which stop at a separating axis once it
// clears sureGap(), against the verdicts of the full distance between the outlines: the
// same on random outlines, and with the band put at each pair's own distance, just inside
// and just outside it (so kUnsure on one side, a decision on the other).
#include "primitive_contacts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace mpm::mujoco::contact {
namespace {

using geometry::Rectangle;

// The verdict of cylinderCylinder() from the full distance (its definition).
Verdict twoCylinders(double d, const Rectangle& a, const Rectangle& b, const Tolerance& tol) {
  if (d > tol.band) return Verdict::kSeparate;
  const double deep = tol.band + tol.band * tol.band * (1.0 / a.hv + 1.0 / b.hv) / 4.0;
  return d < -deep ? Verdict::kTouch : Verdict::kUnsure;
}

TEST(CylinderVerdicts, AreThoseOfTheFullDistance) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  int decided = 0, unsure = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec3 c{u(rng), u(rng), 0.1}, axis{std::cos(3 * u(rng)), std::sin(3 * u(rng)), 0.0};
    const double length = std::hypot(axis.x, axis.y);
    const Vec3 unit_axis{axis.x / length, axis.y / length, 0.0};
    const Rectangle cylinder = cylinderShadow(c, unit_axis, 0.05 + 0.5 * unit(rng), 0.05);
    const double angle = M_PI * u(rng);
    const Rectangle box{u(rng),
                        u(rng),
                        std::cos(angle),
                        std::sin(angle),
                        0.02 + 0.3 * unit(rng),
                        0.02 + 0.3 * unit(rng)};
    const Rectangle other =
        cylinderShadow({u(rng), u(rng), 0.1}, {std::cos(angle), std::sin(angle), 0.0},
                       0.05 + 0.5 * unit(rng), 0.04);
    const double to_box = geometry::rectangleDistance(cylinder, box);
    const double to_other = geometry::rectangleDistance(cylinder, other);
    for (double band : {2.1e-6, 1e-3, std::abs(to_box), std::abs(to_other)}) {
      for (double factor : {1.0 - 1e-9, 1.0 - 1e-15, 1.0, 1.0 + 1e-15, 1.0 + 1e-9}) {
        Tolerance tol;
        tol.scale = 3.0;
        tol.band = band * factor;
        const Verdict v = cylinderBox(cylinder, box, tol);
        EXPECT_EQ(v, fromGap(to_box, tol)) << "trial " << trial << " band " << tol.band;
        EXPECT_EQ(cylinderCylinder(cylinder, other, tol),
                  twoCylinders(to_other, cylinder, other, tol))
            << "trial " << trial << " band " << tol.band;
        (v == Verdict::kUnsure ? unsure : decided) += 1;
      }
    }
  }
  EXPECT_GT(unsure, 1000);  // the band's edges were reached
  EXPECT_GT(decided, 100000);
}

TEST(CylinderVerdicts, SureGapClearsTheBandByMoreThanRounding) {
  Tolerance tol;
  tol.band = 2.1e-6;
  tol.scale = 2.2;
  EXPECT_GT(sureGap(tol), tol.band);
  EXPECT_LT(sureGap(tol), tol.band * (1 + 1e-5));
  EXPECT_GT(sureGap(tol) - tol.band, 1000 * std::numeric_limits<double>::epsilon() * tol.scale);
}

}  // namespace
}  // namespace mpm::mujoco::contact
