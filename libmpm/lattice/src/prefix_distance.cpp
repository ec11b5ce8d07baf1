#include "mpm/lattice/prefix_distance.h"

#include <stdexcept>
#include <string>

namespace mpm {

PrefixDistance::PrefixDistance(const Lattice& lattice, ArmChecker& checker,
                               const LatticeConfig& goal, std::size_t joints)
    : lattice_(lattice),
      checker_(checker),
      joints_(joints),
      config_(lattice.dof(), 0),
      q_(lattice.dof(), 0.0) {
  if (joints == 0 || joints > lattice.dof()) {
    throw std::invalid_argument("a prefix distance needs 1 to " + std::to_string(lattice.dof()) +
                                " joints, got " + std::to_string(joints));
  }
  if (!lattice.contains(goal)) {
    throw std::invalid_argument("the goal configuration is not on the lattice");
  }
  std::size_t cells = 1;
  for (std::size_t i = 0; i < joints; ++i) {
    stride_.push_back(static_cast<std::uint32_t>(cells));
    cells *= static_cast<std::size_t>(lattice.maxIndex(i) - lattice.minIndex(i) + 1);
    if (cells > (std::size_t{1} << 31)) {
      throw std::invalid_argument("a prefix lattice of more than 2^31 cells");
    }
  }
  dist_.assign(cells, kUnseen);
  goal_cell_ = cellOf(goal.data());
}

std::size_t PrefixDistance::jointsFor(const Lattice& lattice, std::size_t max_cells) {
  std::size_t joints = 0, cells = 1;
  while (joints + 1 < lattice.dof()) {
    cells *= static_cast<std::size_t>(lattice.maxIndex(joints) - lattice.minIndex(joints) + 1);
    if (cells > max_cells) break;
    ++joints;
  }
  return joints;
}

std::uint32_t PrefixDistance::cellOf(const int* config) const {
  std::uint32_t cell = 0;
  for (std::size_t i = 0; i < joints_; ++i) {
    cell += static_cast<std::uint32_t>(config[i] - lattice_.minIndex(i)) * stride_[i];
  }
  return cell;
}

void PrefixDistance::loadCell(std::uint32_t cell) {
  for (std::size_t i = 0; i < joints_; ++i) {
    const auto size = static_cast<std::uint32_t>(lattice_.maxIndex(i) - lattice_.minIndex(i) + 1);
    config_[i] = static_cast<int>(cell / stride_[i] % size) + lattice_.minIndex(i);
  }
}

void PrefixDistance::discover(std::uint32_t cell, int distance) {
  // config_ holds the cell's values: check its links alone (the later joints' values do
  // not matter to them, so they stay 0).
  for (std::size_t i = 0; i < joints_; ++i) q_[i] = lattice_.toRadians(i, config_[i]);
  ++prefix_checks_;
  if (checker_.isPrefixColliding(q_.data(), joints_)) {
    dist_[cell] = kBlocked;
  } else {
    dist_[cell] = distance;
    queue_.push_back(cell);
  }
}

void PrefixDistance::expandNext() {
  const std::uint32_t cell = queue_[head_++];
  const int next = dist_[cell] + 1;
  loadCell(cell);
  for (int a = 0; a < 2 * static_cast<int>(joints_); ++a) {
    const int joint = Lattice::actionJoint(a);
    const int saved = config_[joint];
    if (!lattice_.applyAction(config_.data(), a)) continue;
    const std::uint32_t neighbour = cellOf(config_.data());
    if (dist_[neighbour] == kUnseen) discover(neighbour, next);
    config_[joint] = saved;
  }
}

int PrefixDistance::distance(const int* config) {
  if (!started_) {
    started_ = true;
    loadCell(goal_cell_);
    discover(goal_cell_, 0);
  }
  const std::uint32_t cell = cellOf(config);
  // Breadth first with unit steps: a cell's distance is final when it is discovered.
  while (dist_[cell] == kUnseen && head_ < queue_.size()) expandNext();
  return dist_[cell] >= 0 ? dist_[cell] : kUnreachable;
}

}  // namespace mpm
