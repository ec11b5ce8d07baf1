#pragma once
// The native planar checker against MuJoCo itself, for its tests: random and lattice
// configurations, configurations bisected to a contact boundary, the same answers and end
// effectors, and clearances that are true lower bounds (planar_arm_checker_test.cpp,
// planar_frames_test.cpp).
//
// Counts scale with the environment variable MPM_EQUALITY_SCALE (default 1); a one-off
// run with e.g. MPM_EQUALITY_SCALE=10 checks millions of configurations.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "mpm/mujoco/collision_checker.h"
#include "mpm/mujoco/planar_arm_checker.h"
#include "mpm/mujoco/scene.h"

namespace mpm::test {

using mujoco::ArmJoint;
using mujoco::CollisionChecker;
using mujoco::PlanarArmChecker;
using mujoco::Scene;

inline int scaled(int count) {
  const char* env = std::getenv("MPM_EQUALITY_SCALE");
  const double scale = env ? std::atof(env) : 1.0;
  return std::max(1, static_cast<int>(count * scale));
}

// Uniform over the joint ranges, or on the lattice the planner samples: multiples of
// 2 pi / 2048 (256 units, 8 checks per step) or, a third of the time, of pi / 8, where
// links line up with each other and with the axes (and some just touch an obstacle), so
// that MuJoCo's degenerate branches are taken.
inline std::vector<double> randomConfiguration(std::mt19937& rng, const Scene& scene,
                                               bool on_lattice = false) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double step = unit(rng) < 0.33 ? M_PI / 8 : 2 * M_PI / 2048;
  std::vector<double> q;
  for (const ArmJoint& j : scene.joints()) {
    const double lo = j.wraps ? -M_PI : j.lower, hi = j.wraps ? M_PI : j.upper;
    double v = lo + (hi - lo) * unit(rng);
    if (on_lattice) v = std::clamp(std::round(v / step) * step, lo, hi);
    q.push_back(v);
  }
  return q;
}

using Verdict = PlanarArmChecker::Verdict;

struct Tally {
  long checked = 0, colliding = 0, uncertain = 0, mismatches = 0;
  std::string first_mismatch;
};

// The native checker's verdict and answer at q against MuJoCo's; and the verdict against
// the one of every pair's own test (no pair skipped by the boxes, none answered from the
// memo), which must be the same, kUncertain included.
inline void compareAt(PlanarArmChecker& native, CollisionChecker& mujoco,
                      const std::vector<double>& q, Tally& tally) {
  const bool expected = mujoco.isColliding(q.data());
  const Verdict verdict = native.classify(q.data());
  const Verdict unscreened = native.classifyUnscreened(q.data());
  // isColliding() is classify() where that is certain (and asks MuJoCo where not).
  const bool answer = verdict == Verdict::kUncertain ? native.isColliding(q.data())
                                                     : verdict == Verdict::kColliding;
  ++tally.checked;
  tally.colliding += expected;
  tally.uncertain += verdict == Verdict::kUncertain;
  const bool verdict_wrong =
      verdict != Verdict::kUncertain && (verdict == Verdict::kColliding) != expected;
  if (answer != expected || verdict_wrong || verdict != unscreened) {
    if (tally.mismatches++ == 0) {
      std::ostringstream out;
      out.precision(17);
      out << "MuJoCo " << expected << ", native " << answer << " (verdict "
          << static_cast<int>(verdict) << ", every pair's " << static_cast<int>(unscreened)
          << ") at q =";
      for (double v : q) out << " " << v;
      tally.first_mismatch = out.str();
    }
  }
}

// Pairs of a free and a colliding configuration, bisected (by MuJoCo) to a boundary, then
// compared at distances from 1e-13 to 1e-3 of the segment on both sides: well inside the
// band, where the native checker must hand over to MuJoCo, and just outside it, where it
// must decide alone.
inline void compareNearBoundaries(PlanarArmChecker& native, CollisionChecker& mujoco,
                                  std::mt19937& rng, int count, Tally& tally) {
  const Scene& scene = native.scene();
  for (int found = 0, tries = 0; found < count && tries < 50 * count; ++tries) {
    const bool on_lattice = tries % 2 == 1;
    const auto a = randomConfiguration(rng, scene, on_lattice);
    const auto b = randomConfiguration(rng, scene, on_lattice);
    const bool ca = mujoco.isColliding(a.data()), cb = mujoco.isColliding(b.data());
    if (ca == cb) continue;
    ++found;
    auto at = [&](double t) {
      std::vector<double> q(a.size());
      for (std::size_t i = 0; i < q.size(); ++i) q[i] = a[i] + t * (b[i] - a[i]);
      return q;
    };
    double lo = 0.0, hi = 1.0;  // the answer at lo is ca's, at hi cb's
    for (int i = 0; i < 46; ++i) {
      const double mid = 0.5 * (lo + hi);
      (mujoco.isColliding(at(mid).data()) == ca ? lo : hi) = mid;
    }
    for (double offset : {0.0, 1e-13, 1e-11, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3}) {
      compareAt(native, mujoco, at(lo - offset), tally);
      compareAt(native, mujoco, at(hi + offset), tally);
    }
  }
}

inline void expectEqual(const Tally& tally, const std::string& where) {
  EXPECT_EQ(tally.mismatches, 0) << where << ": first " << tally.first_mismatch;
}

// Random and lattice configurations (`count` of each), `boundaries` boundary pairs, and
// end effectors: the native checker's answers are MuJoCo's, and it rarely needs MuJoCo.
inline void expectSameAnswersAsMujoco(const std::shared_ptr<const Scene>& scene, std::mt19937& rng,
                                      int count, int boundaries) {
  PlanarArmChecker native(scene);
  CollisionChecker mujoco(scene);
  Tally random, lattice, boundary;
  for (int i = 0; i < count; ++i) {
    compareAt(native, mujoco, randomConfiguration(rng, *scene), random);
    compareAt(native, mujoco, randomConfiguration(rng, *scene, true), lattice);
  }
  compareNearBoundaries(native, mujoco, rng, boundaries, boundary);
  expectEqual(random, "random configurations");
  expectEqual(lattice, "lattice configurations");
  expectEqual(boundary, "near contact boundaries");
  EXPECT_LT(random.uncertain, random.checked / 200 + 5);
  for (int i = 0; i < 300; ++i) {
    const auto q = randomConfiguration(rng, *scene);
    const auto a = native.endEffector(q.data()), b = mujoco.endEffector(q.data());
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(a[k], b[k], 1e-12);
  }
}

// For random configurations the native checker calls free, turning one joint by less than
// its certified angle, or all joints so that no point moves as far as the clearance, never
// makes MuJoCo find a contact.
inline void expectClearancesAreLowerBounds(const std::shared_ptr<const Scene>& scene) {
  PlanarArmChecker native(scene);
  CollisionChecker mujoco(scene);
  const std::size_t dof = scene->dof();
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int certified = 0;
  for (int trial = 0; trial < scaled(1500); ++trial) {
    const auto q = randomConfiguration(rng, *scene);
    const double c = native.clearance(q.data());
    if (!(c > 0.0)) continue;
    ASSERT_FALSE(mujoco.isColliding(q.data()));
    ++certified;
    std::vector<double> tight(dof);
    native.jointClearance(q.data(), std::numeric_limits<double>::infinity(), tight.data());
    for (double horizon : {std::numeric_limits<double>::infinity(), 2 * M_PI / 256, 0.0}) {
      std::vector<double> radians(dof);
      native.jointClearance(q.data(), horizon, radians.data());
      for (std::size_t j = 0; j < dof; ++j) {
        // Never looser than the clearance allows, nor (below the horizon) than the tight one.
        ASSERT_GE(tight[j] * (1 + 1e-12), c / native.sweepBound(j));
        ASSERT_GE(radians[j] * (1 + 1e-12), std::min(tight[j], horizon));
        for (double f : {-1.0 + 1e-9, -unit(rng), unit(rng), 1.0 - 1e-9}) {
          auto moved = q;
          moved[j] += f * std::min(radians[j], 4.0);
          ASSERT_FALSE(mujoco.isColliding(moved.data()))
              << "joint " << j << " turned by " << f << " x " << radians[j];
        }
      }
    }
    for (int k = 0; k < 4; ++k) {
      // A random direction scaled so that sum_j sweep_j |dq_j| is just below c.
      std::vector<double> dq(dof);
      double sweep = 0.0;
      for (std::size_t j = 0; j < dof; ++j) {
        dq[j] = 2 * unit(rng) - 1;
        sweep += native.sweepBound(j) * std::abs(dq[j]);
      }
      auto moved = q;
      for (std::size_t j = 0; j < dof; ++j) moved[j] += dq[j] * c * (1 - 1e-9) / sweep;
      ASSERT_FALSE(mujoco.isColliding(moved.data()));
    }
  }
  EXPECT_GT(certified, 50);
}

}  // namespace mpm::test
