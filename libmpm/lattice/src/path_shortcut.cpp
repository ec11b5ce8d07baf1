#include "mpm/lattice/path_shortcut.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace mpm {
namespace {

// Costs are sums of a few distinct values; a replacement must save more than rounding.
constexpr double kCostSlack = 1e-9;

// A lattice path as configurations (dof values each, flat) and the action into each (the
// lattice's noAction() into the start).
struct Path {
  std::size_t dof = 0;
  std::vector<int> configs;
  std::vector<int> actions;

  std::size_t moves() const { return actions.size() - 1; }
  const int* at(std::size_t k) const { return configs.data() + k * dof; }
  void push(const int* config, int action) {
    configs.insert(configs.end(), config, config + dof);
    actions.push_back(action);
  }
};

class Shortcutter {
 public:
  Shortcutter(LatticeProblem& problem, const PathShortcutOptions& options, PathShortcutStats& stats)
      : problem_(problem),
        lattice_(problem.lattice()),
        cost_(problem.options().cost),
        none_(lattice_.noAction()),
        options_(options),
        stats_(stats) {}

  double cost(const Path& path) const {
    double sum = 0.0;
    for (std::size_t k = 1; k < path.actions.size(); ++k) {
      sum += cost_.cost(path.actions[k], path.actions[k - 1], none_);
    }
    return sum;
  }

  /// One pass over `in` into `out`; false if the stop callback ended it.
  bool pass(const Path& in, Path& out) {
    out.dof = in.dof;
    out.configs.clear();
    out.actions.clear();
    out.push(in.at(0), in.actions[0]);
    const std::size_t n = in.moves();
    std::size_t i = 0;
    while (i < n) {
      if (options_.stop && options_.stop()) {
        for (std::size_t k = i + 1; k <= n; ++k) out.push(in.at(k), in.actions[k]);
        return false;
      }
      const std::size_t j = shortcutFrom(in, i, out.actions.back());
      if (j == 0) {
        out.push(in.at(i + 1), in.actions[i + 1]);
        i += 1;
      } else {
        for (std::size_t t = 0; t < moves_.size(); ++t) {
          out.push(stairs_.data() + (t + 1) * in.dof, moves_[t]);
        }
        ++stats_.shortcuts;
        i = j;
      }
    }
    return true;
  }

 private:
  /// Tries the candidates from anchor i of `in`, reached by action `prev` in the path being
  /// built. Returns the end of the sub-path replaced, its staircase in moves_ and stairs_, or
  /// 0 if none is.
  std::size_t shortcutFrom(const Path& in, std::size_t i, int prev) {
    const std::size_t last = std::min(in.moves(), i + options_.max_window);
    const int* a = in.at(i);
    // The excess of the sub-path to j never shrinks with j (a move changes the distance to a
    // by one): none at the window's end, none anywhere in the window.
    int distance = 0;
    for (std::size_t k = 0; k < in.dof; ++k) distance += lattice_.distance(k, a[k], in.at(last)[k]);
    if (static_cast<int>(last - i) == distance) return 0;
    // The window's end first: the longest sub-path, and the whole path where its straight
    // staircase is free and it fits the window.
    if (tryStairs(in, i, last, prev) == Outcome::kFree) return last;
    // Then the nearest candidates outward, while they are free; the farthest is taken. Where
    // the path comes back nearer to a, the excess grows by 2: only the last j of each excess,
    // the farthest reach for that saving, is a candidate.
    auto change = [&](std::size_t j) {
      const std::size_t k = Lattice::actionJoint(in.actions[j]);
      return lattice_.distance(k, a[k], in.at(j)[k]) - lattice_.distance(k, a[k], in.at(j - 1)[k]);
    };
    distance = 0;
    std::size_t best = 0;
    for (std::size_t j = i + 1; j < last; ++j) {
      distance += change(j);
      if (static_cast<int>(j - i) == distance || change(j + 1) > 0) continue;
      const Outcome outcome = tryStairs(in, i, j, prev);
      if (outcome == Outcome::kBlocked) break;
      if (outcome == Outcome::kCostlier) continue;
      best = j;
      best_moves_.swap(moves_);
      best_stairs_.swap(stairs_);
    }
    if (best != 0) {
      moves_.swap(best_moves_);
      stairs_.swap(best_stairs_);
    }
    return best;
  }

  enum class Outcome { kFree, kCostlier, kBlocked };

  /// Builds the staircase from in.at(i) to in.at(j) into moves_ / stairs_ and tells whether
  /// it makes the path cheaper and, if so, whether every move of it is free.
  Outcome tryStairs(const Path& in, std::size_t i, std::size_t j, int prev) {
    buildStairs(in.at(i), in.at(j));
    const std::size_t n = in.moves();
    // Price before checking: what the sub-path and the move after it cost, both ways.
    double before = 0.0, after = 0.0;
    int p = prev;
    for (std::size_t k = i + 1; k <= j; ++k) {
      before += cost_.cost(in.actions[k], p, none_);
      p = in.actions[k];
    }
    p = prev;
    for (int a : moves_) {
      after += cost_.cost(a, p, none_);
      p = a;
    }
    if (j < n) {
      before += cost_.cost(in.actions[j + 1], in.actions[j], none_);
      after += cost_.cost(in.actions[j + 1], p, none_);
    }
    if (!(after < before - kCostSlack)) return Outcome::kCostlier;
    ++stats_.candidates;
    // The configurations first, coarse to fine: the ends lie on the path and are free, the
    // middle is where a staircase leaves it farthest, and isMoveFree may only be asked from a
    // configuration known to be free.
    const std::size_t m = moves_.size();
    std::size_t top = 1;
    while (top * 2 < m) top *= 2;
    for (std::size_t stride = top; stride >= 1; stride /= 2) {
      for (std::size_t t = stride; t < m; t += 2 * stride) {
        if (!problem_.isFree(stairs_.data() + t * in.dof)) return Outcome::kBlocked;
      }
    }
    for (std::size_t t = 0; t < m; ++t) {
      ++stats_.edges_checked;
      if (!problem_.isMoveFree(stairs_.data() + t * in.dof, moves_[t])) return Outcome::kBlocked;
    }
    return Outcome::kFree;
  }

  /// The staircase from a to b: each joint's moves spread along the way in proportion, the
  /// next move always that of the joint whose next half-way line the segment crosses first
  /// (ties: the lowest joint). stairs_ holds its m + 1 configurations, a first.
  void buildStairs(const int* a, const int* b) {
    const std::size_t dof = lattice_.dof();
    const int units = lattice_.units();
    length_.assign(dof, 0);
    done_.assign(dof, 0);
    sign_.assign(dof, 1);
    std::size_t total = 0;
    for (std::size_t k = 0; k < dof; ++k) {
      int diff = b[k] - a[k];
      if (lattice_.joint(k).wraps) {  // the short way round, + for half a turn
        if (diff > units / 2) diff -= units;
        if (diff <= -units / 2) diff += units;
      }
      sign_[k] = diff < 0 ? -1 : 1;
      length_[k] = std::abs(diff);
      total += length_[k];
    }
    moves_.resize(total);
    stairs_.resize((total + 1) * dof);
    std::copy(a, a + dof, stairs_.begin());
    for (std::size_t step = 0; step < total; ++step) {
      std::size_t best = dof;
      for (std::size_t k = 0; k < dof; ++k) {
        if (done_[k] == length_[k]) continue;
        // Joint k's next half-way line is at fraction (2 done + 1) / (2 length).
        if (best == dof || static_cast<long long>(2 * done_[k] + 1) * length_[best] <
                               static_cast<long long>(2 * done_[best] + 1) * length_[k]) {
          best = k;
        }
      }
      ++done_[best];
      moves_[step] = static_cast<int>(2 * best) + (sign_[best] > 0 ? 0 : 1);
      int* row = stairs_.data() + (step + 1) * dof;
      std::copy_n(row - dof, dof, row);
      lattice_.applyAction(row, moves_[step]);
    }
  }

  LatticeProblem& problem_;
  const Lattice& lattice_;
  const CostModel& cost_;
  const int none_;
  const PathShortcutOptions& options_;
  PathShortcutStats& stats_;
  std::vector<int> length_, done_, sign_, moves_, stairs_, best_moves_, best_stairs_;
};

}  // namespace

void requireValid(const PathShortcutOptions& options) {
  if (options.max_window < 2) {
    throw std::invalid_argument("shortcut max_window must be >= 2 moves, got " +
                                std::to_string(options.max_window));
  }
  if (options.max_passes < 1) {
    throw std::invalid_argument("shortcut max_passes must be >= 1, got " +
                                std::to_string(options.max_passes));
  }
}

PathShortcutStats shortcutPath(LatticeProblem& problem, std::vector<StateKey>& path,
                               const PathShortcutOptions& options) {
  const auto begin = std::chrono::steady_clock::now();
  requireValid(options);
  if (path.empty()) throw std::invalid_argument("cannot shortcut an empty path");
  const Lattice& lattice = problem.lattice();
  Path current;
  current.dof = lattice.dof();
  std::vector<int> config(lattice.dof());
  for (std::size_t k = 0; k < path.size(); ++k) {
    lattice.decode(path[k], config.data());
    const int action =
        k == 0 ? lattice.noAction() : lattice.actionBetween(current.at(k - 1), config.data());
    if (action < 0) {
      throw std::invalid_argument("path states " + std::to_string(k - 1) + " and " +
                                  std::to_string(k) + " are not one unit move apart");
    }
    current.push(config.data(), action);
  }

  PathShortcutStats stats;
  const std::uint64_t checks_before = problem.collisionChecks();
  Shortcutter shortcutter(problem, options, stats);
  stats.cost_before = shortcutter.cost(current);
  Path next;
  while (stats.passes < options.max_passes) {
    ++stats.passes;
    const std::uint64_t shortcuts = stats.shortcuts;
    stats.stopped = !shortcutter.pass(current, next);
    std::swap(current, next);
    if (stats.stopped || stats.shortcuts == shortcuts) break;
  }
  stats.cost_after = shortcutter.cost(current);
  path.resize(current.actions.size());
  for (std::size_t k = 0; k < path.size(); ++k) {
    path[k] = problem.stateKey(current.at(k), current.actions[k]);
  }
  stats.collision_checks = problem.collisionChecks() - checks_before;
  stats.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  return stats;
}

}  // namespace mpm
