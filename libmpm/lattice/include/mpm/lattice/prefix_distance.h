#pragma once
// A cost-to-go bound for configuration goals that sees obstacles: the lattice distance of
// the first k joints' values to the goal's, on the lattice of those k joints alone, around
// the cells where the links those joints move collide by themselves
// (ArmChecker::isPrefixColliding). A small pattern database, in search terms.
//
// Why it is admissible: every configuration of a collision-free path has first values
// whose links do not collide, and each unit move changes one joint, so the path's first k
// values walk the small lattice through free cells (a move of a later joint stays in its
// cell), and the path makes at least d_k moves of those joints plus the L1 distance of
// the others:  h(q) = d_k(q[0, k)) + sum_{i >= k} |q_i - goal_i|.
// Why it is consistent where A* needs it: along a collision-free edge both cells are free
// and adjacent (or one), so h changes by at most one move. A cell the goal's cannot be
// reached from gives kUnreachable: no configuration with those first values can reach the
// goal, which also ends a hopeless search early.
//
// Lazy: an A* search over the small lattice from the goal's cell towards the first asked
// cell (the search's start), resumed until the asked cell is closed, its distance then
// final (a reverse resumable A*, as in Silver's cooperative pathfinding, 2005). Its
// heuristic is the L1 distance to that first cell, so it checks the cells between the
// goal's and the start's rather than every cell nearer the goal than the start is, which
// a breadth-first search checked: on a hard 4-link task, most of a three-joint lattice
// (16.9 M cells at 256 units, about a second) before the search's first expansion. The
// distances are the same whatever the order of the queries. The distance to the start
// that a search from the goal needs takes the cells the distance to the goal has checked
// already, and vice versa (shareChecks).
//
// Stoppable: the first query can expand much of the small lattice (0.2 s, 2 M checks, on a
// hard 4-link task), so a query polls a stop callback every kCellsPerStopPoll cells it expands
// and, once it fires, returns kStopped instead of a distance. The search towards the first
// cell stops between two cells, where it is still exact, and the next query goes on from
// there: the same distances as if it had never stopped.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "mpm/lattice/arm_checker.h"
#include "mpm/lattice/lattice.h"

namespace mpm {

class PrefixDistance {
 public:
  static constexpr int kUnreachable = std::numeric_limits<int>::max();
  /// distance() was stopped before it knew the answer.
  static constexpr int kStopped = std::numeric_limits<int>::min();
  /// Cells expanded between two polls of distance()'s stop callback: 256 took 28-36 us on
  /// arm4_experiment's first three joints (about 270 prefix checks of 0.1 us), so a poll
  /// that reads the clock (25-50 ns) costs 0.1-0.2 % of the search, and a limit is kept to
  /// well under a millisecond.
  static constexpr unsigned kCellsPerStopPoll = 256;

  /// Throws std::invalid_argument if `joints` is 0 or more than the lattice's, or `goal`
  /// is not on the lattice. The checker must outlive this object.
  PrefixDistance(const Lattice& lattice, ArmChecker& checker, const LatticeConfig& goal,
                 std::size_t joints);
  ~PrefixDistance();
  PrefixDistance(const PrefixDistance&) = delete;
  PrefixDistance& operator=(const PrefixDistance&) = delete;

  /// From now on each of the two reads which cells collide from the other where it has
  /// checked them, instead of checking them again; the same distances. Until either is
  /// destroyed. Throws std::invalid_argument unless both cover the same joints of the same
  /// lattice with the same checker (the same cells, the same verdicts).
  void shareChecks(PrefixDistance& other);
  /// Whether shareChecks(other) is allowed: the same joints of the same lattice, checker.
  bool canShareChecks(const PrefixDistance& other) const {
    return &other.lattice_ == &lattice_ && &other.checker_ == &checker_ && other.joints_ == joints_;
  }

  /// At least how many moves of the first joints() joints every collision-free path from
  /// `config` (dof() values, only the first joints() read) to the goal makes;
  /// kUnreachable if there is no such path; kStopped if `stop`, polled every
  /// kCellsPerStopPoll cells expanded (counted over all queries, and first thing when asked
  /// again after a stop), returned true first.
  int distance(const int* config, const std::function<bool()>& stop = {});

  /// Whether distance(config) is final already: its cell closed, or seen to be blocked.
  bool known(const int* config) const {
    const std::uint32_t cell = cellOf(config);
    return closed(cell) || dist(cell) == kBlocked;
  }

  std::size_t joints() const { return joints_; }
  std::size_t cells() const { return cells_; }
  /// Cells whose prefix was checked so far.
  std::uint64_t prefixChecks() const { return prefix_checks_; }
  /// O(1): a search limited in memory asks at every expansion.
  std::size_t bytes() const {
    return cells_ * sizeof(int) + closed_.capacity() * sizeof(std::uint64_t) +
           buckets_.capacity() * sizeof(buckets_[0]) + open_slots_ * sizeof(std::uint32_t);
  }

  /// The most leading joints, at most dof - 1, whose lattice has at most `max_cells`
  /// cells; 0 if not even the first one's does.
  static std::size_t jointsFor(const Lattice& lattice, std::size_t max_cells);

 private:
  static constexpr int kUnseen = -1;
  static constexpr int kBlocked = -2;
  /// A cell's entry: kUnseen, kBlocked or its distance so far (final once closed).
  int dist(std::uint32_t cell) const { return ~dist_[cell]; }
  void setDist(std::uint32_t cell, int value) { dist_[cell] = ~value; }
  std::uint32_t cellOf(const int* config) const;
  /// Sets digit_ and q_ to `cell`'s values.
  void loadCell(std::uint32_t cell);
  /// Checks `cell`, whose values q_ holds, and opens it at `distance` if free.
  void discover(std::uint32_t cell, int distance, int heuristic);
  /// Closes the open cell of least f; false if none is open.
  bool expandNext();
  void open(std::uint32_t cell, int f);
  bool closed(std::uint32_t cell) const { return (closed_[cell / 64] >> (cell % 64)) & 1u; }
  /// The heuristic at digit_: the moves of all joints to the target's digits.
  int heuristicAtDigits() const {
    int h = 0;
    for (std::size_t i = 0; i < joints_; ++i) h += jointMoves(i, digit_[i]);
    return h;
  }
  /// Joint i's part of the heuristic at digit d: its moves to the target's digit.
  int jointMoves(std::size_t i, std::uint32_t d) const {
    const std::uint32_t gap = d > target_[i] ? d - target_[i] : target_[i] - d;
    return static_cast<int>(wraps_[i] ? std::min(gap, size_[i] - gap) : gap);
  }

  const Lattice& lattice_;
  ArmChecker& checker_;
  std::size_t joints_;
  std::vector<std::uint32_t> stride_, size_;  ///< per joint: cell stride, number of values
  /// per joint: 2^64 / size + 1, so that a cell's digit is a multiply, not a division
  /// (three divisions were a fifth of a cell's expansion)
  std::vector<std::uint64_t> inverse_;
  std::vector<bool> wraps_;
  /// Per cell, its entry's complement (dist()), so that kUnseen is 0 and the table can come
  /// from calloc: a large block is fresh zeroed pages from the kernel, touched only where the
  /// search goes. Filling 16.9 M cells with kUnseen took 24 ms (mostly page faults) before
  /// the first query, where no limit is polled, once per direction.
  struct Free {
    void operator()(int* p) const { std::free(p); }
  };
  std::unique_ptr<int[], Free> dist_;
  std::size_t cells_ = 0;
  std::vector<std::uint64_t> closed_;  ///< per cell, a bit
  /// The open cells by f = distance + heuristic, whole numbers: a stack per f (the latest
  /// first, the deeper), a cell listed again when its distance drops (the older listing
  /// is closed by then when popped). The heuristic is consistent, so f never falls below
  /// the least open one (min_f_); emptied stacks are freed.
  std::vector<std::vector<std::uint32_t>> buckets_;
  std::size_t min_f_ = 0;
  std::size_t open_slots_ = 0;  ///< the buckets' capacities summed
  bool started_ = false;
  std::uint32_t goal_cell_ = 0;
  std::vector<std::uint32_t> target_;  ///< the first asked cell's digits
  std::vector<std::uint32_t> digit_;   ///< the expanded cell's values less their minimum
  std::vector<double> q_;
  std::uint64_t prefix_checks_ = 0;
  unsigned until_poll_ = kCellsPerStopPoll;  ///< cells to expand before the next poll
  PrefixDistance* other_ = nullptr;          ///< shareChecks
};

}  // namespace mpm
