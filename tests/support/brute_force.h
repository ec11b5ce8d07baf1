#pragma once
// Reference answers for lattice planning, written independently of the planner: a plain
// Dijkstra over (configuration, previous move) states with std::map, edges checked by
// sampling the move directly through an ArmChecker (no caches), the cost formula spelled
// out on vectors. Slow and obviously right.

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <random>

#include "mpm/lattice/arm_checker.h"
#include "mpm/lattice/lattice_planner.h"

namespace mpm::test {

struct BruteForceWorld {
  int units = 32;
  std::vector<bool> wraps;  ///< per joint
  std::vector<int> lo, hi;  ///< per joint lattice index bounds (ignored when wrapping)
  int checks_per_step = 8;
  double smoothness = 0.0;  ///< 0: unit cost; > 0: smooth cost |a| + c |a - prev|
  bool smooth = false;
};

/// A move: joint and direction; (-1, 0) is "at rest".
struct Move {
  int joint = -1;
  int sign = 0;
  bool operator<(const Move& o) const { return std::tie(joint, sign) < std::tie(o.joint, o.sign); }
};

inline double moveCost(const BruteForceWorld& w, int dof, Move a, Move prev) {
  if (!w.smooth) return 1.0;
  std::vector<int> va(dof, 0), vp(dof, 0);
  va[a.joint] = a.sign;
  if (prev.joint >= 0) vp[prev.joint] = prev.sign;
  double l1 = 0.0, diff = 0.0;
  for (int i = 0; i < dof; ++i) {
    l1 += std::abs(va[i]);
    diff += std::abs(va[i] - vp[i]);
  }
  return l1 + w.smoothness * diff;
}

/// Next index of joint j after moving by sign, or nullopt when that leaves the range.
inline std::optional<int> stepJoint(const BruteForceWorld& w, int j, int value, int sign) {
  int v = value + sign;
  if (w.wraps[j]) {
    const int half = w.units / 2;
    if (v >= half) v -= w.units;
    if (v < -half) v += w.units;
    return v;
  }
  if (v < w.lo[j] || v > w.hi[j]) return std::nullopt;
  return v;
}

inline bool configFree(ArmChecker& checker, const BruteForceWorld& w, const std::vector<int>& c) {
  std::vector<double> q(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) q[i] = c[i] * 2.0 * M_PI / w.units;
  return !checker.isColliding(q.data());
}

/// The move's end at its own lattice angles, and the samples between stepped up from the
/// move's lower end (the lattice's definition, the same points both ways). The end's
/// value must exist (stepJoint).
inline bool moveFree(ArmChecker& checker, const BruteForceWorld& w, const std::vector<int>& c,
                     int joint, int sign) {
  const double delta = 2.0 * M_PI / w.units;
  std::vector<int> end = c;
  end[joint] = *stepJoint(w, joint, c[joint], sign);
  const std::vector<int>& low = sign > 0 ? c : end;
  const int n = w.checks_per_step;
  std::vector<double> q(c.size());
  for (int t = 1; t <= n; ++t) {
    const std::vector<int>& at = t == n ? end : low;
    for (std::size_t i = 0; i < c.size(); ++i) q[i] = at[i] * delta;
    if (t < n) q[joint] += delta * (sign > 0 ? t : n - t) / n;
    if (checker.isColliding(q.data())) return false;
  }
  return true;
}

/// Optimal cost from `start` to any configuration satisfying `is_goal`, or nullopt if none
/// is reachable. The start is assumed free.
inline std::optional<double> bruteForceCost(
    ArmChecker& checker, const BruteForceWorld& w, const std::vector<int>& start,
    const std::function<bool(const std::vector<int>&)>& is_goal) {
  using State = std::pair<std::vector<int>, Move>;
  const int dof = static_cast<int>(start.size());
  std::map<State, double> dist;
  std::map<std::pair<std::vector<int>, Move>, bool> edge_cache;  // (config, move) -> free
  using Item = std::pair<double, State>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const State s0{start, Move{}};
  dist[s0] = 0.0;
  open.push({0.0, s0});
  while (!open.empty()) {
    auto [d, s] = open.top();
    open.pop();
    if (d > dist[s]) continue;
    if (is_goal(s.first)) return d;
    for (int j = 0; j < dof; ++j) {
      for (int sign : {1, -1}) {
        auto next = stepJoint(w, j, s.first[j], sign);
        if (!next) continue;
        const Move a{j, sign};
        auto key = std::make_pair(s.first, a);
        auto it = edge_cache.find(key);
        if (it == edge_cache.end()) {
          it = edge_cache.emplace(key, moveFree(checker, w, s.first, j, sign)).first;
        }
        if (!it->second) continue;
        State t{s.first, w.smooth ? a : Move{}};
        t.first[j] = *next;
        const double nd = d + moveCost(w, dof, a, s.second);
        auto found = dist.find(t);
        if (found == dist.end() || nd < found->second - 1e-12) {
          dist[t] = nd;
          open.push({nd, t});
        }
      }
    }
  }
  return std::nullopt;
}

// The joints of a toy arm's lattice: the first wraps, the others span +-pi.
inline std::vector<JointRange> toyJointRanges(int n) {
  std::vector<JointRange> r{{"j1", true, 0, 0}};
  for (int i = 1; i < n; ++i) r.push_back({"j" + std::to_string(i + 1), false, -M_PI, M_PI});
  return r;
}

// The brute-force world matching a lattice of joints that wrap or span +-pi.
inline BruteForceWorld worldOf(const Lattice& lattice, int checks, const CostModel& cost) {
  BruteForceWorld w;
  w.units = lattice.units();
  for (std::size_t i = 0; i < lattice.dof(); ++i) {
    w.wraps.push_back(lattice.joint(i).wraps);
    // Independent of the lattice's own bounds: +-pi at `units` per turn is +-units/2.
    w.lo.push_back(-lattice.units() / 2);
    w.hi.push_back(lattice.units() / 2);
  }
  w.checks_per_step = checks;
  w.smooth = cost.kind() == CostModel::Kind::kSmooth;
  w.smoothness = cost.smoothness();
  return w;
}

inline LatticeConfig randomFree(std::mt19937& rng, const Lattice& lattice, ArmChecker& arm) {
  for (;;) {
    LatticeConfig c(lattice.dof());
    for (std::size_t i = 0; i < c.size(); ++i) {
      c[i] = std::uniform_int_distribution<int>(lattice.minIndex(i), lattice.maxIndex(i))(rng);
    }
    std::vector<double> q = lattice.toRadians(c);
    if (!arm.isColliding(q.data())) return c;
  }
}

// Checks, independently of the planner, that `plan` is a chain of free unit moves from the
// start to a goal, and returns its cost by the brute-force cost formula.
inline double verifiedCost(const LatticePlan& plan, ArmChecker& arm, const BruteForceWorld& w,
                           const std::function<bool(const LatticeConfig&)>& is_goal) {
  EXPECT_FALSE(plan.path.empty());
  EXPECT_TRUE(is_goal(plan.path.back()));
  double cost = 0.0;
  Move prev;
  const int dof = static_cast<int>(plan.path.front().size());
  for (std::size_t k = 1; k < plan.path.size(); ++k) {
    const LatticeConfig& a = plan.path[k - 1];
    const LatticeConfig& b = plan.path[k];
    int moved = -1, sign = 0;
    for (int j = 0; j < dof; ++j) {
      if (a[j] == b[j]) continue;
      EXPECT_EQ(moved, -1) << "two joints move in one step " << k;
      moved = j;
      sign = stepJoint(w, j, a[j], 1) == b[j] ? 1 : -1;
      EXPECT_EQ(stepJoint(w, j, a[j], sign), b[j]) << "not a unit move at step " << k;
    }
    EXPECT_GE(moved, 0) << "a step that does not move, at " << k;
    if (moved < 0) return -1;
    EXPECT_TRUE(moveFree(arm, w, a, moved, sign)) << "colliding move at step " << k;
    cost += moveCost(w, dof, {moved, sign}, prev);
    prev = w.smooth ? Move{moved, sign} : Move{};
  }
  return cost;
}

}  // namespace mpm::test
