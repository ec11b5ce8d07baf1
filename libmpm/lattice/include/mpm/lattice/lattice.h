#pragma once
// The lattice of joint angles: `units` steps per full turn (delta = 2 pi / units), a
// configuration is an integer vector, joint i at value k * delta. A limited joint's values
// are the multiples of delta inside its range; a wrapping joint's index lives in
// [-units/2, units/2) and is taken modulo units (matching OMPL's SO2 range [-pi, pi)).
//
// Search states pack the configuration, plus the previous action for cost models that
// need it, into one 64-bit key: the joints' values one after another, the action on top.
// A lattice of more than 2^28 configurations (four joints at 256 units) keeps neighbours
// together instead: the key's lowest bits are the two low bits of every joint's value (a
// block of 4 values per joint, 4^dof keys), the rest of each value above them. A 4-link
// block is then one 256-key page of the state tables' direct index (KeyTable), and most of
// a state's successors share its page: packed one after another, a 4-link WA* search spent
// a third of its time waiting for index pages, seven per expansion. Smaller lattices' pages
// stay in the cache either way, and there the blocked layout's extra shifts cost 2-link
// searches 7 %.
//
// A lattice whose key would not fit 64 bits (eight joints at 256 units, up to kMaxJoints)
// does not pack (packs()): its states are interned by the problem instead (LatticeStates),
// and encode / decode are not to be called.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mpm/search/search_problem.h"

namespace mpm {

/// A joint's range as the robot model gives it, in radians.
struct JointRange {
  std::string name;
  bool wraps = false;  ///< unlimited revolute joint: 2 pi periodic
  double lower = 0.0;  ///< meaningful only when !wraps
  double upper = 0.0;
};

using LatticeConfig = std::vector<int>;

class Lattice {
 public:
  static constexpr int kDefaultUnits = 256;
  /// Configurations checked per unit move unless told otherwise, by every planner: the
  /// lattice's edges (LatticeProblemOptions) and OMPL's motions (MujocoMotionValidator).
  static constexpr int kDefaultChecksPerStep = 8;
  /// Radians of rounding a joint value may lie outside its range: ranges given in degrees
  /// and converted to radians must admit their ends (180 deg is index units / 2 although
  /// pi is not exactly representable).
  static constexpr double kRangeSlack = 1e-9;
  /// The most joints a lattice has: two actions a joint are one 64-bit mask of moves (the
  /// collision cache's), and the MuJoCo model takes no more either.
  static constexpr std::size_t kMaxJoints = 32;

  /// Throws std::invalid_argument if units < 4 or odd, there are no joints or more than
  /// kMaxJoints, or a range is empty at this resolution or not finite.
  Lattice(int units, std::vector<JointRange> joints);

  /// Whether a configuration and a previous action fit one 64-bit key (encode); if not,
  /// the states must be interned (LatticeStates).
  bool packs() const { return packs_; }

  int units() const { return units_; }
  double delta() const { return delta_; }
  std::size_t dof() const { return joints_.size(); }
  const JointRange& joint(std::size_t i) const { return joints_[i]; }
  int minIndex(std::size_t i) const { return min_[i]; }
  int maxIndex(std::size_t i) const { return max_[i]; }

  /// Actions are the 2 dof() unit moves: action a moves joint a / 2 by +1 (a even) or -1.
  int numActions() const { return 2 * static_cast<int>(dof()); }
  /// The "previous action" of a state reached by no move (the start): the arm is at rest.
  int noAction() const { return numActions(); }
  static int actionJoint(int action) { return action / 2; }
  static int actionSign(int action) { return action % 2 == 0 ? 1 : -1; }

  bool contains(const LatticeConfig& config) const;
  /// Moves `config` by `action`; false (config untouched) if that leaves a limited range.
  /// (This and encode / decode are inline: the search calls them ~10 times per expansion.)
  bool applyAction(int* config, int action) const {
    const int i = actionJoint(action);
    int v = config[i] + actionSign(action);
    if (v > max_[i] || v < min_[i]) {
      if (!joints_[i].wraps) return false;
      v = v > max_[i] ? min_[i] : max_[i];
    }
    config[i] = v;
    return true;
  }
  /// The action that moves `from` to `to` (configurations of the lattice), or -1 if they
  /// are not one unit move apart.
  int actionBetween(const int* from, const int* to) const;

  /// Index of joint i nearest to `radians`; wrapping joints are normalised. `snap` receives
  /// |radians - value| (short way round on wrapping joints). Throws if not finite or
  /// outside a limited joint's range by more than half a step.
  int nearestIndex(std::size_t i, double radians, double* snap = nullptr) const;
  LatticeConfig nearest(const std::vector<double>& radians, double* max_snap = nullptr) const;
  double toRadians(std::size_t /*joint*/, int index) const { return index * delta_; }
  std::vector<double> toRadians(const LatticeConfig& config) const;

  /// |a - b| on joint i, the short way round on a wrapping joint.
  int distance(std::size_t i, int a, int b) const;
  /// Sum over joints of distance(): the L1 metric of the lattice, in units.
  int distance(const LatticeConfig& a, const LatticeConfig& b) const;

  /// Only if packs().
  StateKey encode(const int* config, int prev_action) const {
    StateKey key = static_cast<StateKey>(prev_action) << action_shift_;
    for (std::size_t i = 0; i < dof(); ++i) {
      const auto v = static_cast<StateKey>(config[i] - min_[i]);
      if (!blocked_) {
        key |= v << high_shift_[i];
      } else {
        key |= (v & low_mask_[i]) << low_shift_[i] | (v >> low_bits_[i]) << high_shift_[i];
      }
    }
    return key;
  }
  StateKey encode(const LatticeConfig& config, int prev_action) const {
    return encode(config.data(), prev_action);
  }
  void decode(StateKey key, int* config) const {
    for (std::size_t i = 0; i < dof(); ++i) {
      StateKey v = (key >> high_shift_[i]) & high_mask_[i];
      if (blocked_) v = v << low_bits_[i] | ((key >> low_shift_[i]) & low_mask_[i]);
      config[i] = static_cast<int>(v) + min_[i];
    }
  }
  /// Whether keys keep blocks of neighbours together (see the file comment).
  bool blocked() const { return blocked_; }
  LatticeConfig decode(StateKey key) const;
  int previousAction(StateKey key) const { return static_cast<int>(key >> action_shift_); }
  /// The key with the previous action cleared: identifies the configuration alone.
  StateKey configurationKey(StateKey key) const { return key & config_mask_; }
  /// Every key encode() makes is below this: with the previous action (noAction() at most)
  /// or with 0 in its place.
  std::uint64_t keyBound(bool with_action) const {
    const std::uint64_t configs = std::uint64_t{config_mask_} + 1;
    return with_action ? configs * static_cast<std::uint64_t>(numActions() + 1) : configs;
  }

 private:
  int units_;
  double delta_;
  std::vector<JointRange> joints_;
  std::vector<int> min_, max_;
  bool packs_ = true;
  bool blocked_ = false;
  // Per joint: where its value's low bits (low_bits_ of them, if blocked_) and the rest sit
  // in a key.
  std::vector<int> low_shift_, low_bits_, high_shift_;
  std::vector<StateKey> low_mask_, high_mask_;
  int action_shift_ = 0;
  StateKey config_mask_ = 0;
};

}  // namespace mpm
