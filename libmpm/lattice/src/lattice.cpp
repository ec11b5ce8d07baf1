#include "mpm/lattice/lattice.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mpm {
namespace {

// Bound on |index| of a limited joint: indices and their differences stay far inside int
// (converting a larger double to int is undefined behaviour), and no real arm comes near.
constexpr double kMaxIndex = 1 << 30;

int bitsFor(std::uint64_t values) {
  int bits = 0;
  while ((std::uint64_t{1} << bits) < values) ++bits;
  return bits;
}

std::string jointLabel(const JointRange& joint, std::size_t i) {
  std::ostringstream out;
  out << "joint " << i;
  if (!joint.name.empty()) out << " '" << joint.name << "'";
  return out.str();
}

}  // namespace

Lattice::Lattice(int units, std::vector<JointRange> joints)
    : units_(units), delta_(2.0 * M_PI / units), joints_(std::move(joints)) {
  if (units < 4 || units % 2 != 0) {
    throw std::invalid_argument("units must be an even number >= 4, got " + std::to_string(units));
  }
  if (joints_.empty()) throw std::invalid_argument("a lattice needs at least one joint");
  if (joints_.size() > kMaxJoints) {
    throw std::invalid_argument("a lattice has at most " + std::to_string(kMaxJoints) +
                                " joints, the arm has " + std::to_string(joints_.size()));
  }
  std::vector<int> bits;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const JointRange& j = joints_[i];
    int lo, hi;
    if (j.wraps) {
      lo = -units / 2;
      hi = units / 2 - 1;
    } else {
      if (!std::isfinite(j.lower) || !std::isfinite(j.upper) || j.lower > j.upper) {
        std::ostringstream msg;
        msg << jointLabel(j, i) << ": invalid range [" << j.lower << ", " << j.upper << "]";
        throw std::invalid_argument(msg.str());
      }
      const double lo_index = std::ceil(j.lower / delta_ - Lattice::kRangeSlack);
      const double hi_index = std::floor(j.upper / delta_ + Lattice::kRangeSlack);
      if (lo_index < -kMaxIndex || hi_index > kMaxIndex) {
        std::ostringstream msg;
        msg << jointLabel(j, i) << ": range [" << j.lower << ", " << j.upper
            << "] is too wide for a lattice (at most " << kMaxIndex * delta_ << " rad either way)";
        throw std::invalid_argument(msg.str());
      }
      lo = static_cast<int>(lo_index);
      hi = static_cast<int>(hi_index);
      if (lo > hi) {
        std::ostringstream msg;
        msg << jointLabel(j, i) << ": range [" << j.lower << ", " << j.upper
            << "] holds no lattice value at " << units << " units per turn";
        throw std::invalid_argument(msg.str());
      }
    }
    min_.push_back(lo);
    max_.push_back(hi);
    bits.push_back(bitsFor(static_cast<std::uint64_t>(hi - lo) + 1));
  }
  // Blocked keys: the block's bits first (2 per joint, fewer for a joint of fewer values),
  // then the rest of each value. Otherwise the values one after another.
  int total = 0;
  for (int b : bits) total += b;
  constexpr int kBlockedAbove = 28;  // bits of configurations
  blocked_ = total > kBlockedAbove;
  const int block_bits = blocked_ ? 2 : 0;
  int shift = 0;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    low_bits_.push_back(std::min(bits[i], block_bits));
    low_shift_.push_back(shift);
    low_mask_.push_back((StateKey{1} << low_bits_[i]) - 1);
    shift += low_bits_[i];
  }
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const int high_bits = bits[i] - low_bits_[i];
    high_shift_.push_back(shift);
    // Below 64 bits: a joint of more values than that would not fit the check below.
    high_mask_.push_back(high_bits >= 63 ? ~StateKey{0} : (StateKey{1} << high_bits) - 1);
    shift += high_bits;
  }
  action_shift_ = shift;
  const int action_bits = bitsFor(static_cast<std::uint64_t>(numActions()) + 1);
  if (shift + action_bits > 64) {
    packs_ = false;  // interned (LatticeStates): no key layout
    blocked_ = false;
    return;
  }
  config_mask_ = (StateKey{1} << shift) - 1;  // shift <= 62 here
}

bool Lattice::contains(const LatticeConfig& config) const {
  if (config.size() != dof()) return false;
  for (std::size_t i = 0; i < dof(); ++i) {
    if (config[i] < min_[i] || config[i] > max_[i]) return false;
  }
  return true;
}

int Lattice::actionBetween(const int* from, const int* to) const {
  int action = -1;
  for (std::size_t i = 0; i < dof(); ++i) {
    const int d = to[i] - from[i];
    if (d == 0) continue;
    if (action >= 0) return -1;  // a second joint moves
    // +1, or a wrap from the top of the range to its bottom; -1, or the other wrap.
    const bool wrap = joints_[i].wraps;
    if (d == 1 || (wrap && d == min_[i] - max_[i])) {
      action = static_cast<int>(2 * i);
    } else if (d == -1 || (wrap && d == max_[i] - min_[i])) {
      action = static_cast<int>(2 * i + 1);
    } else {
      return -1;
    }
  }
  return action;
}

int Lattice::nearestIndex(std::size_t i, double radians, double* snap) const {
  const JointRange& j = joints_[i];
  if (!std::isfinite(radians)) {
    std::ostringstream msg;
    msg << jointLabel(j, i) << ": value " << radians << " is not a finite angle";
    throw std::invalid_argument(msg.str());
  }
  if (j.wraps) {
    // Reduce to [-pi, pi] before rounding: an angle of any finite size (1e300 rad) has an
    // index that no integer type holds, and std::lround of it is unspecified.
    const double reduced = std::remainder(radians, 2.0 * M_PI);
    const long k = std::lround(reduced / delta_);
    long m = ((k % units_) + units_) % units_;  // [0, units)
    if (m >= units_ / 2) m -= units_;
    const double value = static_cast<double>(m) * delta_;
    if (snap) *snap = std::abs(std::remainder(reduced - value, 2.0 * M_PI));
    return static_cast<int>(m);
  }
  // The range check comes before rounding, so the index below always fits an int.
  if (radians < j.lower - Lattice::kRangeSlack || radians > j.upper + Lattice::kRangeSlack) {
    std::ostringstream msg;
    msg << jointLabel(j, i) << ": value " << radians << " rad is outside its range [" << j.lower
        << ", " << j.upper << "]";
    throw std::invalid_argument(msg.str());
  }
  long k = std::lround(radians / delta_);
  if (k < min_[i]) k = min_[i];
  if (k > max_[i]) k = max_[i];
  if (snap) *snap = std::abs(radians - static_cast<double>(k) * delta_);
  return static_cast<int>(k);
}

LatticeConfig Lattice::nearest(const std::vector<double>& radians, double* max_snap) const {
  if (radians.size() != dof()) {
    throw std::invalid_argument("expected " + std::to_string(dof()) + " joint values, got " +
                                std::to_string(radians.size()));
  }
  LatticeConfig config(dof());
  double worst = 0.0;
  for (std::size_t i = 0; i < dof(); ++i) {
    double snap = 0.0;
    config[i] = nearestIndex(i, radians[i], &snap);
    worst = std::max(worst, snap);
  }
  if (max_snap) *max_snap = worst;
  return config;
}

std::vector<double> Lattice::toRadians(const LatticeConfig& config) const {
  std::vector<double> q(config.size());
  for (std::size_t i = 0; i < config.size(); ++i) q[i] = toRadians(i, config[i]);
  return q;
}

int Lattice::distance(std::size_t i, int a, int b) const {
  int d = std::abs(a - b);
  if (joints_[i].wraps) d = std::min(d, units_ - d);
  return d;
}

int Lattice::distance(const LatticeConfig& a, const LatticeConfig& b) const {
  int sum = 0;
  for (std::size_t i = 0; i < dof(); ++i) sum += distance(i, a[i], b[i]);
  return sum;
}

LatticeConfig Lattice::decode(StateKey key) const {
  LatticeConfig config(dof());
  decode(key, config.data());
  return config;
}

}  // namespace mpm
