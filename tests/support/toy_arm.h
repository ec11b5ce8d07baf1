#pragma once
// A planar arm of zero-thickness segments among disc obstacles: an ArmChecker with an
// obvious geometry, so lattice-layer tests need no MuJoCo. Adjacent links never collide;
// non-adjacent links collide when their segments come closer than `self_distance`.

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "mpm/lattice/arm_checker.h"

namespace mpm::test {

struct Disc {
  double x, y, r;
};

class ToyArm : public ArmChecker {
 public:
  ToyArm(std::vector<double> links, std::vector<Disc> discs, double self_distance = 0.05)
      : links_(std::move(links)), discs_(std::move(discs)), self_distance_(self_distance) {}

  std::size_t dof() const override { return links_.size(); }

  bool isColliding(const double* q) override {
    ++collision_checks_;
    return collides(q, links_.size());
  }

  /// The first `joints` links move with the first `joints` joints alone.
  bool isPrefixColliding(const double* q, std::size_t joints) override {
    return collides(q, joints);
  }
  bool checksPrefixes() const override { return true; }

  std::array<double, 3> endEffector(const double* q) override {
    const auto p = joints(q);
    return {p.back()[0], p.back()[1], 0.0};
  }

  /// Distances from each joint to the tip along the chain (what a Scene reports).
  std::vector<double> reachFromJoint() const {
    std::vector<double> r(links_.size());
    double sum = 0.0;
    for (std::size_t i = links_.size(); i-- > 0;) r[i] = (sum += links_[i]);
    return r;
  }

  /// `count` discs of radius in [rmin, rmax] placed uniformly in [-reach, reach]^2 but not
  /// over the base.
  static std::vector<Disc> randomDiscs(std::mt19937& rng, int count, double reach, double rmin,
                                       double rmax) {
    std::uniform_real_distribution<double> pos(-reach, reach), rad(rmin, rmax);
    std::vector<Disc> out;
    while (static_cast<int>(out.size()) < count) {
      Disc d{pos(rng), pos(rng), rad(rng)};
      if (std::hypot(d.x, d.y) > d.r + 0.2) out.push_back(d);
    }
    return out;
  }

 private:
  using P = std::array<double, 2>;
  /// Whether links [0, n) touch a disc or each other (reads q[0, n) only).
  bool collides(const double* q, std::size_t n) const {
    const auto p = joints(q, n);
    for (std::size_t i = 0; i < n; ++i) {
      for (const Disc& d : discs_) {
        if (segmentPointDistance(p[i], p[i + 1], {d.x, d.y}) < d.r) return true;
      }
      for (std::size_t k = i + 2; k < n; ++k) {
        if (segmentDistance(p[i], p[i + 1], p[k], p[k + 1]) < self_distance_) return true;
      }
    }
    return false;
  }
  std::vector<P> joints(const double* q) const { return joints(q, links_.size()); }
  std::vector<P> joints(const double* q, std::size_t n) const {
    std::vector<P> p{{0.0, 0.0}};
    double angle = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      angle += q[i];
      p.push_back(
          {p.back()[0] + links_[i] * std::cos(angle), p.back()[1] + links_[i] * std::sin(angle)});
    }
    return p;
  }
  static double segmentPointDistance(P a, P b, P c) {
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((c[0] - a[0]) * dx + (c[1] - a[1]) * dy) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(a[0] + t * dx - c[0], a[1] + t * dy - c[1]);
  }
  static double cross(P o, P a, P b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  }
  static double segmentDistance(P a, P b, P c, P d) {
    const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
      return 0.0;
    return std::min({segmentPointDistance(a, b, c), segmentPointDistance(a, b, d),
                     segmentPointDistance(c, d, a), segmentPointDistance(c, d, b)});
  }

  std::vector<double> links_;
  std::vector<Disc> discs_;
  double self_distance_;
};

}  // namespace mpm::test
