#pragma once
// The planning problem on the joint lattice as a SearchProblem: unit moves, a cost model,
// a cfg, xy, position or pose goal with its admissible, consistent heuristic, and edge checks at
// `checks_per_step` configurations per unit move, all cached so that no configuration and
// no edge is checked twice in one search.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "mpm/lattice/arm_checker.h"
#include "mpm/lattice/cost_model.h"
#include "mpm/lattice/goal_set_distance.h"
#include "mpm/lattice/lattice.h"
#include "mpm/lattice/prefix_distance.h"
#include "mpm/lattice/task.h"
#include "mpm/search/key_table.h"
#include "mpm/search/search_problem.h"

namespace mpm {

struct LatticeProblemOptions {
  /// Configurations checked per unit move: those at fractions t / C, t = 1..C, of it (the
  /// move's start is valid by the time the edge is checked). C = 1 checks the end only.
  int checks_per_step = Lattice::kDefaultChecksPerStep;
  CostModel cost = CostModel::unit();
  /// Bound the cost to go with what the links nearest the base collide with: cfg goals by
  /// PrefixDistance when the checker can check prefixes, xy goals by GoalSetDistance when
  /// the whole lattice has at most prefix_cells configurations (better heuristics, same
  /// optimal costs). Off: the plain L1 distance, and the end effector's straight distance.
  bool prefix_heuristic = true;
  /// The prefix lattice's largest size in cells (4 bytes each): picks how many leading
  /// joints PrefixDistance covers, and up to which size GoalSetDistance covers a lattice.
  std::size_t prefix_cells = std::size_t{1} << 18;
};

class LatticeProblem : public SearchProblem {
 public:
  /// `max_ee_step` bounds how far the end effector moves in one unit move (used by the xy
  /// heuristic); see maxEndEffectorStep(). Throws std::invalid_argument on a bad option.
  LatticeProblem(const Lattice& lattice, ArmChecker& checker, Goal goal,
                 LatticeProblemOptions options, double max_ee_step);

  void successors(StateKey state, std::vector<Successor>& out) override;
  bool isEdgeValid(StateKey from, StateKey to) override;
  bool isGoal(StateKey state) override;
  /// kHeuristicStopped if the stop (setStop) ended the prefix distance's search, or the
  /// goal set's build, before the value was known; their tables stay exact for later asks.
  double heuristic(StateKey state) override;
  std::uint64_t keyBound() const override { return lattice_.keyBound(keep_action_); }
  /// The collision cache numbers configurations: when a state is its configuration (the
  /// key keeps no action), the search indexes its nodes by that number (SearchProblem::
  /// indexesStates) and one look-up per successor serves both.
  bool indexesStates() const override { return !keep_action_; }
  std::uint32_t stateIndex(StateKey state) override {
    return vertices_.findOrInsert(lattice_.configurationKey(state));
  }
  /// The configuration of record `index` (its key keeps no action, as the state's). The
  /// search asks for the state it is about to expand, so successors() takes the record from
  /// here instead of looking the configuration up again.
  StateKey indexedState(std::uint32_t index) override {
    named_vertex_ = index;
    return named_key_ = vertices_[index].key;
  }
  std::size_t indexedStates() const override { return vertices_.size(); }
  /// The vertex and edge cache (its capacity).
  std::size_t memoryBytes() const override;
  /// One expansion records at most its successors' and their moves' end configurations.
  std::size_t memoryGrowthBound() const override {
    return vertices_.growthBytes(2 * static_cast<std::size_t>(lattice_.numActions()));
  }

  /// Whether the problem with start and goal swapped has the same paths, read backwards,
  /// at the same costs: a cfg goal, and a cost model that prices a move alike both ways
  /// (no turn costs, which depend on the previous move). A move's samples are then the
  /// reverse move's, bit for bit (both are stepped up from the move's lower end), so a path
  /// found backwards passes the forward checks too.
  bool isReversible() const {
    return !keep_action_ && std::holds_alternative<ConfigurationGoal>(goal_);
  }

  /// The prefix distance shares its cells' checks with `other`'s (PrefixDistance::
  /// shareChecks), if both have one over the same joints of the same lattice and checker:
  /// for the two ends of a search both ways. False if not.
  bool sharePrefixChecks(LatticeProblem& other);

  /// The callback the heuristic's own searches poll (PrefixDistance::distance,
  /// GoalSetDistance::build), every so many cells: the search's limits, which a search
  /// polls only between expansions, and one heuristic can take a second to answer. Empty
  /// (the default): never stopped.
  void setStop(std::function<bool()> stop) { stop_ = std::move(stop); }
  const std::function<bool()>& stop() const { return stop_; }

  /// The key of a configuration reached by no move (the start).
  StateKey startKey(const LatticeConfig& config) const;
  /// The search state of `config` reached by `action` (the lattice's noAction() for the
  /// start): the key keeps the action only when the cost model needs it, and carries 0 in
  /// its place otherwise, so that keys stay below lattice_.keyBound(false) and the search
  /// can index them directly.
  StateKey stateKey(const int* config, int action) const {
    return lattice_.encode(config, keep_action_ ? action : 0);
  }
  /// Whether a configuration is collision-free (cached).
  bool isFree(const int* config);
  bool isFree(const LatticeConfig& config) { return isFree(config.data()); }
  /// Distance of the end effector to the goal point: in the plane for xy goals, in space
  /// for position and pose goals (0 for cfg goals).
  double goalDistance(const int* config);
  /// Angle between the end effector's orientation and a pose goal's (0 for other goals).
  double orientationDistance(const int* config);
  /// The goal point's tolerance (0 for cfg goals).
  double goalTolerance() const;
  /// The goal, as validated (a pose goal's quaternion normalised).
  const Goal& goal() const { return goal_; }

  const Lattice& lattice() const { return lattice_; }
  const LatticeProblemOptions& options() const { return options_; }
  /// The cfg goal's prefix distance, if the heuristic uses one.
  const PrefixDistance* prefixDistance() const { return prefix_ ? &*prefix_ : nullptr; }
  /// Replaces a cfg goal's prefix distance by one over more joints, as many as a prefix
  /// lattice of at most `max_cells` cells has, if that is more than it has (and the options
  /// and the checker allow a prefix heuristic at all); true if it did. For a search that
  /// starts over (planOnLattice's escalation): the new heuristic dominates the old one, and
  /// the collision cache stays.
  bool widenPrefixHeuristic(std::size_t max_cells);
  /// The xy goal's goal-set distance, if the heuristic uses one: built at the first
  /// heuristic query (GoalSetDistance::built), under the stop.
  const GoalSetDistance* goalSetDistance() const { return goal_set_ ? &*goal_set_ : nullptr; }
  /// Whether edge (`config`, `action`) is collision-free, checked once and cached.
  /// `config` must be known free (isFree): the result is recorded for the reverse move too.
  bool isMoveFree(const int* config, int action);
  /// Configurations the checker has checked so far (for all users of the problem).
  std::uint64_t collisionChecks() const { return checker_.collisionChecks(); }

 private:
  enum : std::uint8_t { kUnknown = 0, kFree = 1, kColliding = 2 };
  /// What is known of one configuration: 16 bytes (a full 3-link lattice has 16.9 M of
  /// them). The masks have a bit per action, 30 at most, which is why 15 joints are the
  /// limit. The xy goal distance is not cached: the search asks for a state's heuristic
  /// once per push and tests it for the goal once, so a cache would save little forward
  /// kinematics for 8 bytes more each.
  struct Vertex {
    StateKey key;                      ///< the configuration, encoded with no action
    std::uint32_t edges_checked : 30;  ///< bit a: the move by action a has been checked
    std::uint32_t status : 2;          ///< kUnknown, kFree or kColliding
    std::uint32_t edges_free;          ///< bit a: ... and is free
    static Vertex fresh(StateKey key) { return {key, 0, kUnknown, 0}; }
  };
  static_assert(sizeof(Vertex) == 16, "the documented memory figures assume 16 bytes");
  /// The index of `config`'s record (stable; a reference is not, across an insertion).
  std::uint32_t vertex(const int* config);
  /// isFree and isMoveFree for a configuration whose record index is known: the eager
  /// search checks every edge of the state it expands, whose record successors() looked up.
  bool isFree(std::uint32_t index, const int* config);
  /// `end` is the record of the move's end if known, else kNoVertex.
  bool isMoveFree(std::uint32_t index, const int* config, int action, std::uint32_t end);
  bool checkConfiguration(const double* q);
  /// q_ = the configuration's joint values in radians.
  void loadRadians(const int* config);

  const Lattice& lattice_;
  ArmChecker& checker_;
  Goal goal_;
  LatticeProblemOptions options_;
  double max_ee_step_;
  bool keep_action_;
  std::vector<int> scratch_, scratch2_;
  /// The state successors() last listed, its configuration and its successors by action
  /// (kNoKey where the move leaves the range), for isEdgeValid.
  static constexpr StateKey kNoKey = ~StateKey{0};
  StateKey expanded_ = kNoKey;
  /// Its record, once an edge from it is checked: Lazy A* checks edges from the states it
  /// pops, not from the one it expanded last, and need not pay the look-up.
  static constexpr std::uint32_t kNoVertex = ~std::uint32_t{0};
  std::uint32_t expanded_vertex_ = kNoVertex;
  /// The record indexedState() named last, and its key.
  std::uint32_t named_vertex_ = kNoVertex;
  StateKey named_key_ = kNoKey;
  StateKey goal_key_ = 0;  ///< a cfg goal's configuration, encoded with no action
  std::vector<int> expanded_config_;
  std::array<StateKey, 32> expanded_successor_{};
  std::array<std::uint32_t, 32> expanded_index_{};  ///< their records, if indexesStates()
  bool prefetch_;  ///< whether successors() prefetches their records' index entries
  std::vector<double> q_;
  KeyTable<Vertex> vertices_;
  std::optional<PrefixDistance> prefix_;
  std::optional<GoalSetDistance> goal_set_;
  std::function<bool()> stop_;
};

/// Largest end-effector displacement of one unit move, an upper bound from the distances
/// `reach_from_joint[i]` between joint i's axis and the end effector (over all
/// configurations; the sum of the segment lengths from joint i to the tip bounds it):
/// rotating by delta moves a point at radius r by the chord 2 r sin(delta / 2).
double maxEndEffectorStep(const std::vector<double>& reach_from_joint, double delta);

}  // namespace mpm
