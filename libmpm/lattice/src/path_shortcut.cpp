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

// The monotone staircase from a to b that follows the straight segment between them: joint
// k makes length(k) moves, the short way round, and move m of joint k (m = 0, 1, ...) comes
// at the fraction (2 m + 1) / (2 length(k)) of the way, where the segment crosses the
// half-way line between two of its values; moves at the same fraction go lowest joint first.
class Staircase {
 public:
  explicit Staircase(const Lattice& lattice)
      : lattice_(lattice),
        a_(lattice.dof()),
        length_(lattice.dof()),
        action_(lattice.dof()),
        count_(lattice.dof()) {}

  /// Sets the ends; returns the number of moves.
  std::size_t aim(const int* a, const int* b) {
    const int units = lattice_.units();
    total_ = 0;
    for (std::size_t k = 0; k < lattice_.dof(); ++k) {
      a_[k] = a[k];
      int diff = b[k] - a[k];
      if (lattice_.joint(k).wraps) {  // the short way round, + for half a turn
        if (diff > units / 2) diff -= units;
        if (diff <= -units / 2) diff += units;
      }
      action_[k] = static_cast<int>(2 * k) + (diff < 0 ? 1 : 0);
      length_[k] = std::abs(diff);
      total_ += static_cast<std::size_t>(length_[k]);
    }
    return total_;
  }

  int length(std::size_t k) const { return length_[k]; }
  int action(std::size_t k) const { return action_[k]; }

  /// The configuration after t moves (0 < t < moves), into `out`, without walking the t
  /// moves: the counts of the t earliest moves, from the proportional guess corrected move
  /// by move (the guess is off by at most about (dof + 1) / 2 moves a joint).
  void at(std::size_t t, int* out) {
    const std::size_t dof = lattice_.dof();
    std::size_t sum = 0;
    for (std::size_t k = 0; k < dof; ++k) {
      const auto l = static_cast<std::size_t>(length_[k]);
      count_[k] = static_cast<int>(std::min(l, (2 * t * l + total_) / (2 * total_)));
      sum += static_cast<std::size_t>(count_[k]);
    }
    for (;;) {
      // The earliest move not taken and the latest taken.
      std::size_t next = dof, latest = dof;
      for (std::size_t k = 0; k < dof; ++k) {
        if (count_[k] < length_[k] && (next == dof || before(k, count_[k], next, count_[next]))) {
          next = k;
        }
        if (count_[k] > 0 &&
            (latest == dof || before(latest, count_[latest] - 1, k, count_[k] - 1))) {
          latest = k;
        }
      }
      if (sum < t) {
        ++count_[next], ++sum;
      } else if (sum > t) {
        --count_[latest], --sum;
      } else if (next < dof && latest < dof &&
                 before(next, count_[next], latest, count_[latest] - 1)) {
        ++count_[next], --count_[latest];
      } else {
        break;
      }
    }
    for (std::size_t k = 0; k < dof; ++k) {
      int v = a_[k] + (action_[k] % 2 == 0 ? count_[k] : -count_[k]);
      if (v > lattice_.maxIndex(k)) v -= lattice_.units();  // wrapped: at most half a turn
      if (v < lattice_.minIndex(k)) v += lattice_.units();
      out[k] = v;
    }
  }

  /// Its moves, in order, and its moves() + 1 configurations (dof() values each), a first.
  void build(std::vector<int>& moves, std::vector<int>& configs) {
    const std::size_t dof = lattice_.dof();
    moves.resize(total_);
    configs.resize((total_ + 1) * dof);
    std::copy(a_.begin(), a_.end(), configs.begin());
    std::fill(count_.begin(), count_.end(), 0);
    for (std::size_t step = 0; step < total_; ++step) {
      std::size_t next = dof;
      for (std::size_t k = 0; k < dof; ++k) {
        if (count_[k] < length_[k] && (next == dof || before(k, count_[k], next, count_[next]))) {
          next = k;
        }
      }
      ++count_[next];
      moves[step] = action_[next];
      int* row = configs.data() + (step + 1) * dof;
      std::copy_n(row - dof, dof, row);
      lattice_.applyAction(row, moves[step]);
    }
  }

 private:
  /// Whether move m of joint j comes before move n of joint k.
  bool before(std::size_t j, int m, std::size_t k, int n) const {
    const long long x = static_cast<long long>(2 * m + 1) * length_[k];
    const long long y = static_cast<long long>(2 * n + 1) * length_[j];
    return x < y || (x == y && j < k);
  }

  const Lattice& lattice_;
  std::vector<int> a_, length_, action_, count_;
  std::size_t total_ = 0;
};

class Shortcutter {
 public:
  Shortcutter(LatticeProblem& problem, const PathShortcutOptions& options, PathShortcutStats& stats)
      : problem_(problem),
        lattice_(problem.lattice()),
        cost_(problem.options().cost),
        none_(lattice_.noAction()),
        options_(options),
        stats_(stats),
        stairs_(lattice_),
        config_(lattice_.dof()) {}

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
          out.push(configs_.data() + (t + 1) * in.dof, moves_[t]);
        }
        ++stats_.shortcuts;
        i = j;
      }
    }
    return true;
  }

 private:
  /// Tries the candidates from anchor i of `in`, reached by action `prev` in the path being
  /// built. Returns the end of the sub-path replaced, its staircase in moves_ and configs_,
  /// or 0 if none is.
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
      best_configs_.swap(configs_);
    }
    if (best != 0) {
      moves_.swap(best_moves_);
      configs_.swap(best_configs_);
    }
    return best;
  }

  enum class Outcome { kFree, kCostlier, kBlocked };

  /// Whether the staircase from in.at(i) to in.at(j) makes the path cheaper and, if so,
  /// whether every move of it is free; if it is, its moves and configurations are in moves_
  /// and configs_.
  Outcome tryStairs(const Path& in, std::size_t i, std::size_t j, int prev) {
    const std::size_t m = stairs_.aim(in.at(i), in.at(j));
    // Price before checking: what the sub-path costs and what the staircase would, both with
    // the move after them when its cost depends on theirs.
    double before = 0.0, after = 0.0;
    int p = prev;
    for (std::size_t k = i + 1; k <= j; ++k) {
      before += cost_.cost(in.actions[k], p, none_);
      p = in.actions[k];
    }
    bool built = false;
    if (cost_.needsPreviousAction()) {
      stairs_.build(moves_, configs_);
      built = true;
      p = prev;
      for (int a : moves_) {
        after += cost_.cost(a, p, none_);
        p = a;
      }
      if (j < in.moves()) {
        before += cost_.cost(in.actions[j + 1], in.actions[j], none_);
        after += cost_.cost(in.actions[j + 1], p, none_);
      }
    } else {
      for (std::size_t k = 0; k < lattice_.dof(); ++k) {
        after += stairs_.length(k) * cost_.cost(stairs_.action(k), none_, none_);
      }
    }
    if (!(after < before - kCostSlack)) return Outcome::kCostlier;
    ++stats_.candidates;
    // The configurations first, coarse to fine: the ends lie on the path and are free, the
    // middle is where a staircase leaves it farthest, and isMoveFree may only be asked from a
    // configuration known to be free.
    std::size_t top = 1;
    while (top * 2 < m) top *= 2;
    for (std::size_t stride = top; stride >= 1; stride /= 2) {
      for (std::size_t t = stride; t < m; t += 2 * stride) {
        stairs_.at(t, config_.data());
        if (!problem_.isFree(config_.data())) return Outcome::kBlocked;
      }
    }
    if (!built) stairs_.build(moves_, configs_);
    for (std::size_t t = 0; t < m; ++t) {
      ++stats_.edges_checked;
      if (!problem_.isMoveFree(configs_.data() + t * in.dof, moves_[t])) return Outcome::kBlocked;
    }
    return Outcome::kFree;
  }

  LatticeProblem& problem_;
  const Lattice& lattice_;
  const CostModel& cost_;
  const int none_;
  const PathShortcutOptions& options_;
  PathShortcutStats& stats_;
  Staircase stairs_;
  std::vector<int> config_, moves_, configs_, best_moves_, best_configs_;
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
    problem.configuration(path[k], config.data());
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
