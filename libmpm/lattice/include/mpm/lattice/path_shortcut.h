#pragma once
// Lattice path shortcutting: replaces sub-paths of a search's path by cheaper lattice paths
// between the same two configurations, checked exactly as the search checks its edges.
//
// Under the unit cost a sub-path from a to b costs at least the lattice's L1 distance between
// them (the short way round on wrapping joints); Weighted A*'s paths exceed it where they
// detour, a joint going and coming back. The candidate that replaces a sub-path is the
// monotone staircase from a to b that follows the straight segment between them: its unit
// moves in the order the segment crosses the half-way lines between lattice values (a
// Bresenham line in n dimensions; Bresenham, IBM Systems Journal, 1965), each joint the short
// way round. It replaces the sub-path when every move is free by LatticeProblem::isMoveFree
// (the search's edge check, resolution and cache) and the path's cost by the problem's cost
// model drops, counting the move after the sub-path too (the smooth model prices a move by
// the one before). Shortcutting as in Geraerts and Overmars, "Creating high-quality paths for
// motion planning", IJRR 2007, kept on the lattice and deterministic: no random pairs.
//
// One pass walks the path from the start. From the current configuration a (the anchor) it
// looks at the path's next `max_window` moves; the sub-path to a later configuration b is a
// candidate when it is longer than the L1 distance from a to b. The window's end is tried
// first (the longest sub-path: a path that fits the window becomes optimal at once where the
// straight staircase from its start to its end is free), then the nearest candidates outward
// while they are free, of which the farthest is taken:
// among the b with the same excess only the last before the excess grows again (the farthest
// reach for that saving) is a candidate. A staircase's configurations are checked coarse to
// fine before its moves, so a blocked one usually costs one check. b becomes the next anchor,
// or, if nothing was taken, the anchor moves one step on. Passes repeat while one shortens the
// path, at most `max_passes` times.
//
// Assumptions: the path is a chain of unit moves of the problem's lattice from a free start,
// every move free by isMoveFree (a search's result). The start and the end stay as they are,
// so a goal the end satisfied stays satisfied; every configuration of the result is free and
// every move of it is free by isMoveFree, so the result is a valid lattice path of the same
// problem, never costlier than the input. The staircase tends to turn at every other step, so
// under the smooth cost model (turns cost extra) it rarely wins; the cost comparison decides.
// The default limits are what docs/PERFORMANCE.md ("Path shortcutting") measured.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "mpm/lattice/lattice_problem.h"
#include "mpm/search/search_problem.h"

namespace mpm {

struct PathShortcutOptions {
  /// Longest sub-path, in moves, one candidate replaces: bounds the work per anchor.
  std::size_t max_window = 128;
  /// Passes over the path at most (a pass that shortens nothing ends them earlier).
  int max_passes = 2;
  /// Polled before every anchor; returning true keeps the path as shortened so far.
  std::function<bool()> stop;
};

struct PathShortcutStats {
  double cost_before = 0.0;            ///< the input path's cost, by the problem's cost model
  double cost_after = 0.0;             ///< the result's
  std::uint64_t shortcuts = 0;         ///< sub-paths replaced
  std::uint64_t candidates = 0;        ///< staircases checked (cheaper ones only)
  std::uint64_t edges_checked = 0;     ///< isMoveFree calls (cached answers included)
  std::uint64_t collision_checks = 0;  ///< configurations the checker checked meanwhile
  int passes = 0;
  bool stopped = false;  ///< the stop callback ended it early
  double time_ms = 0.0;  ///< wall clock
};

/// Throws std::invalid_argument naming the option if max_window < 2 or max_passes < 1.
void requireValid(const PathShortcutOptions& options);

/// Shortcuts `path` (state keys as bestFirstSearch returns them, start first) in place; the
/// keys of the result follow the problem's convention (LatticeProblem::stateKey). Throws
/// std::invalid_argument for options out of range (requireValid), an empty path or one that
/// is not a chain of unit moves.
PathShortcutStats shortcutPath(LatticeProblem& problem, std::vector<StateKey>& path,
                               const PathShortcutOptions& options = {});

}  // namespace mpm
