#pragma once
// A cost-to-go bound for end-effector (xy) goals on small lattices: the number of unit
// moves from a configuration to the nearest goal configuration (one whose end effector is
// within the tolerance of the point), over the whole lattice, around the cells where the
// links of all joints but the last collide by themselves (ArmChecker::isPrefixColliding).
//
// Why it is admissible: a collision-free path ends at a goal configuration, moves one
// joint by one unit per move, and never enters a cell whose leading links collide, so it
// makes at least the breadth-first distance's moves. Why it is consistent: along an edge
// both ends are free cells one move apart. It also bounds the plain xy heuristic (d - tol)
// / max_ee_step from above: each move brings the end effector at most max_ee_step closer.
//
// Built whole at once (build()): the goal set is found first (a coarse pass over blocks of
// configurations skips every block whose centre is too far from the point for any of its
// configurations to be within the tolerance), then one breadth-first search from all goal
// cells covers the lattice. For 2 links at 256 units that is 65,536 cells, well under a
// millisecond; a lattice allowed more cells (LatticeProblemOptions::prefix_cells) takes
// longer, so build() polls a stop callback and, stopped, leaves nothing half-built behind
// (the next build() starts over): an unfinished table would call cells it has not reached
// unreachable.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "mpm/lattice/arm_checker.h"
#include "mpm/lattice/lattice.h"

namespace mpm {

class GoalSetDistance {
 public:
  static constexpr int kUnreachable = std::numeric_limits<int>::max();

  /// Checks between two polls of build()'s stop callback while it finds the goal set and
  /// the blocked cells (each check a few microseconds), and cells between two polls of its
  /// breadth-first search (tens of nanoseconds each).
  static constexpr unsigned kChecksPerStopPoll = 64;
  static constexpr unsigned kCellsPerStopPoll = 4096;

  /// `ee_distance(config)`: the end effector's distance to the goal point, the very function
  /// the goal test compares with `tolerance`; `max_step` bounds how far one unit move moves
  /// the end effector. Throws std::invalid_argument if the lattice has more than
  /// `max_cells` configurations or max_step is not positive. Prefix collisions are used
  /// when the checker can check prefixes (and the arm has 2 joints or more). Builds
  /// nothing yet: build(). Both functions and the checker must outlive this object.
  GoalSetDistance(const Lattice& lattice, ArmChecker& checker,
                  std::function<double(const int*)> ee_distance, double tolerance, double max_step,
                  std::size_t max_cells);

  /// Builds the goal set and the distances, unless built already; false if `stop`, polled
  /// as above, returned true first (then nothing is built, and the next call starts over).
  bool build(const std::function<bool()>& stop = {});
  bool built() const { return built_; }

  /// Moves to the nearest goal configuration through unblocked cells; kUnreachable if none.
  /// Once built.
  int distance(const int* config) const { return dist_[cellOf(config)]; }
  /// Exactly ee_distance(config) <= tolerance. Once built.
  bool isGoal(const int* config) const { return goal_[cellOf(config)] != 0; }

  std::size_t cells() const { return dist_.size(); }
  std::size_t goalCells() const { return goal_cells_; }
  /// ee_distance calls and prefix checks build() made (a stopped build's included).
  std::uint64_t distanceCalls() const { return distance_calls_; }
  std::uint64_t prefixChecks() const { return prefix_checks_; }
  std::size_t bytes() const { return dist_.capacity() * sizeof(int) + goal_.capacity(); }

  /// Whether the lattice has at most `max_cells` configurations.
  static bool fits(const Lattice& lattice, std::size_t max_cells);

 private:
  std::uint32_t cellOf(const int* config) const {
    std::uint32_t cell = 0;
    for (std::size_t i = 0; i < stride_.size(); ++i) {
      cell += static_cast<std::uint32_t>(config[i] - lattice_.minIndex(i)) * stride_[i];
    }
    return cell;
  }
  class Poll;
  void loadCell(std::uint32_t cell, int* config) const;
  /// build()'s steps, each polling `stop` from its first check or cell on; false if stopped.
  bool findGoals(const std::function<bool()>& stop);
  bool blockedCells(std::vector<std::uint8_t>& blocked, const std::function<bool()>& stop);
  bool breadthFirst(const std::vector<std::uint8_t>& blocked, const std::function<bool()>& stop);

  const Lattice& lattice_;
  ArmChecker& checker_;
  std::function<double(const int*)> ee_distance_;
  double tolerance_;
  double max_step_;
  bool built_ = false;
  std::vector<std::uint32_t> stride_, size_;
  std::vector<int> dist_;
  std::vector<std::uint8_t> goal_;
  std::size_t goal_cells_ = 0;
  std::uint64_t distance_calls_ = 0;
  std::uint64_t prefix_checks_ = 0;
};

}  // namespace mpm
