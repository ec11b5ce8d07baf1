#include "mpm/lattice/goal_set_distance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mpm {
namespace {

/// Side of the coarse pass's blocks, in units per joint: 4 keeps the blocks' radius (in
/// end-effector metres, 2 dof max_step) small enough that few blocks near the point pass.
constexpr int kBlock = 4;

/// How much farther than the bound a block centre must be to be skipped: the bound is exact
/// arithmetic, the distances are rounded.
constexpr double kRoundingMargin = 1e-9;

}  // namespace

bool GoalSetDistance::fits(const Lattice& lattice, std::size_t max_cells) {
  std::size_t cells = 1;
  for (std::size_t i = 0; i < lattice.dof(); ++i) {
    cells *= static_cast<std::size_t>(lattice.maxIndex(i) - lattice.minIndex(i) + 1);
    if (cells > max_cells) return false;
  }
  return true;
}

/// A stop callback asked at the first and then every `interval`-th call (pollEvery's rule,
/// inlined: a cell of the breadth-first search costs tens of ns), one per step of build().
class GoalSetDistance::Poll {
 public:
  Poll(const std::function<bool()>& stop, unsigned interval) : stop_(stop), interval_(interval) {}
  bool operator()() { return stop_ && calls_++ % interval_ == 0 && stop_(); }

 private:
  const std::function<bool()>& stop_;
  unsigned interval_;
  std::uint64_t calls_ = 0;
};

GoalSetDistance::GoalSetDistance(const Lattice& lattice, ArmChecker& checker,
                                 std::function<double(const int*)> ee_distance, double tolerance,
                                 double max_step, std::size_t max_cells)
    : lattice_(lattice),
      checker_(checker),
      ee_distance_(std::move(ee_distance)),
      tolerance_(tolerance),
      max_step_(max_step) {
  if (!fits(lattice, max_cells)) {
    throw std::invalid_argument("a goal-set distance over more than " + std::to_string(max_cells) +
                                " lattice configurations");
  }
  if (!(max_step > 0.0) || !std::isfinite(max_step)) {
    throw std::invalid_argument("the largest end-effector step must be positive and finite");
  }
  std::uint32_t cells = 1;
  for (std::size_t i = 0; i < lattice.dof(); ++i) {
    stride_.push_back(cells);
    size_.push_back(static_cast<std::uint32_t>(lattice.maxIndex(i) - lattice.minIndex(i) + 1));
    cells *= size_.back();
  }
}

bool GoalSetDistance::build(const std::function<bool()>& stop) {
  if (built_) return true;
  std::vector<std::uint8_t> blocked;
  built_ = findGoals(stop) && blockedCells(blocked, stop) && breadthFirst(blocked, stop);
  if (!built_) {
    // Nothing half-built stays: dist_ would call every cell not reached yet unreachable.
    std::vector<int>().swap(dist_);
    std::vector<std::uint8_t>().swap(goal_);
    goal_cells_ = 0;
  }
  return built_;
}

bool GoalSetDistance::breadthFirst(const std::vector<std::uint8_t>& blocked,
                                   const std::function<bool()>& stop) {
  Poll poll(stop, kCellsPerStopPoll);
  const auto cells = static_cast<std::uint32_t>(goal_.size());
  dist_.assign(cells, kUnreachable);
  // Breadth-first from every free goal cell. The queue keeps each cell's joint values next
  // to it, so that neighbours are found by index arithmetic, not by dividing the index.
  const std::size_t dof = lattice_.dof();
  std::vector<std::uint32_t> queue;
  std::vector<std::uint16_t> values;  // dof per queued cell: its joints' offsets from min
  queue.reserve(cells);
  values.reserve(static_cast<std::size_t>(cells) * dof);
  std::vector<int> config(dof);
  for (std::uint32_t c = 0; c < cells; ++c) {
    if (!goal_[c] || blocked[c]) continue;
    dist_[c] = 0;
    queue.push_back(c);
    loadCell(c, config.data());
    for (std::size_t i = 0; i < dof; ++i) {
      values.push_back(static_cast<std::uint16_t>(config[i] - lattice_.minIndex(i)));
    }
  }
  std::vector<std::uint8_t> wraps(dof);
  for (std::size_t i = 0; i < dof; ++i) wraps[i] = lattice_.joint(i).wraps ? 1 : 0;
  values.resize(static_cast<std::size_t>(cells) * dof);  // each cell is queued once at most
  std::size_t tail = queue.size();
  queue.resize(cells);
  for (std::size_t head = 0; head < tail; ++head) {
    if (poll()) return false;
    const std::uint32_t cell = queue[head];
    const int next_dist = dist_[cell] + 1;
    const std::uint16_t* at = &values[head * dof];
    for (std::size_t i = 0; i < dof; ++i) {
      const std::uint32_t v = at[i];
      const std::uint32_t last = size_[i] - 1;
      // The neighbours' values on joint i, as Lattice::applyAction moves it (a value past a
      // limited range's end is no neighbour: `none`).
      constexpr std::uint32_t none = ~std::uint32_t{0};
      const std::uint32_t up = v < last ? v + 1 : wraps[i] ? 0 : none;
      const std::uint32_t down = v > 0 ? v - 1 : wraps[i] ? last : none;
      for (const std::uint32_t w : {up, down}) {
        if (w == none) continue;
        const std::uint32_t n = cell - v * stride_[i] + w * stride_[i];
        if (blocked[n] || dist_[n] != kUnreachable) continue;
        dist_[n] = next_dist;
        queue[tail] = n;
        std::uint16_t* to = &values[tail * dof];
        std::copy(at, at + dof, to);
        to[i] = static_cast<std::uint16_t>(w);
        ++tail;
      }
    }
  }
  return true;
}

void GoalSetDistance::loadCell(std::uint32_t cell, int* config) const {
  for (std::size_t i = 0; i < stride_.size(); ++i) {
    config[i] = static_cast<int>(cell / stride_[i] % size_[i]) + lattice_.minIndex(i);
  }
}

bool GoalSetDistance::findGoals(const std::function<bool()>& stop) {
  Poll poll(stop, kChecksPerStopPoll);
  std::uint32_t cells = 1;
  for (std::uint32_t size : size_) cells *= size;
  goal_.assign(cells, 0);
  goal_cells_ = 0;
  const std::size_t dof = lattice_.dof();
  const double tolerance = tolerance_;
  // Every configuration of a block is within kBlock / 2 units of its centre on each joint,
  // so its end effector is within dof kBlock / 2 moves of the centre's.
  const double radius = static_cast<double>(dof) * (kBlock / 2) * max_step_;
  std::vector<int> blocks(dof), block(dof, 0), centre(dof), config(dof);
  for (std::size_t i = 0; i < dof; ++i)
    blocks[i] = (static_cast<int>(size_[i]) + kBlock - 1) / kBlock;
  while (true) {
    // A block is one check, or 1 + kBlock^dof where the point may be near.
    if (poll()) return false;
    for (std::size_t i = 0; i < dof; ++i) {
      centre[i] = lattice_.minIndex(i) +
                  std::min(block[i] * kBlock + kBlock / 2, static_cast<int>(size_[i]) - 1);
    }
    ++distance_calls_;
    if (ee_distance_(centre.data()) - radius <= tolerance + kRoundingMargin) {
      // Every configuration of the block, exactly as the goal test decides it.
      std::vector<int> offset(dof, 0);
      while (true) {
        bool inside = true;
        for (std::size_t i = 0; i < dof && inside; ++i) {
          const int v = block[i] * kBlock + offset[i];
          inside = v < static_cast<int>(size_[i]);
          config[i] = lattice_.minIndex(i) + v;
        }
        if (inside) {
          ++distance_calls_;
          if (ee_distance_(config.data()) <= tolerance) {
            goal_[cellOf(config.data())] = 1;
            ++goal_cells_;
          }
        }
        std::size_t i = 0;
        while (i < dof && ++offset[i] == kBlock) offset[i++] = 0;
        if (i == dof) break;
      }
    }
    std::size_t i = 0;
    while (i < dof && ++block[i] == blocks[i]) block[i++] = 0;
    if (i == dof) return true;
  }
}

bool GoalSetDistance::blockedCells(std::vector<std::uint8_t>& blocked,
                                   const std::function<bool()>& stop) {
  Poll poll(stop, kChecksPerStopPoll);
  blocked.assign(goal_.size(), 0);
  const std::size_t dof = lattice_.dof();
  if (dof < 2 || !checker_.checksPrefixes()) return true;
  // The first dof - 1 joints vary fastest (stride 1 upwards), so a cell's prefix is its
  // index modulo the prefix lattice's size.
  const std::size_t k = dof - 1;
  const std::uint32_t prefixes = stride_[k];
  std::vector<std::uint8_t> prefix_blocked(prefixes, 0);
  std::vector<int> config(dof, 0);
  std::vector<double> q(dof, 0.0);
  for (std::uint32_t p = 0; p < prefixes; ++p) {
    if (poll()) return false;
    loadCell(p, config.data());
    for (std::size_t i = 0; i < k; ++i) q[i] = lattice_.toRadians(i, config[i]);
    ++prefix_checks_;
    prefix_blocked[p] = checker_.isPrefixColliding(q.data(), k) ? 1 : 0;
  }
  for (std::size_t c = 0; c < blocked.size(); c += prefixes) {
    std::copy(prefix_blocked.begin(), prefix_blocked.end(), blocked.begin() + c);
  }
  return true;
}

}  // namespace mpm
