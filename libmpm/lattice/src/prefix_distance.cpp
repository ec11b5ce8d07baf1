#include "mpm/lattice/prefix_distance.h"

#include <new>
#include <stdexcept>
#include <string>

namespace mpm {
namespace {
__extension__ using Uint128 = unsigned __int128;  // GCC's and Clang's, for the multiply below
}  // namespace

PrefixDistance::PrefixDistance(const Lattice& lattice, ArmChecker& checker,
                               const LatticeConfig& goal, std::size_t joints)
    : lattice_(lattice), checker_(checker), joints_(joints), q_(lattice.dof(), 0.0) {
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
    size_.push_back(static_cast<std::uint32_t>(lattice.maxIndex(i) - lattice.minIndex(i) + 1));
    wraps_.push_back(lattice.joint(i).wraps);
    inverse_.push_back(size_.back() > 1 ? ~std::uint64_t{0} / size_.back() + 1 : 0);
    cells *= size_.back();
    if (cells > (std::size_t{1} << 31)) {
      throw std::invalid_argument("a prefix lattice of more than 2^31 cells");
    }
  }
  static_assert(~kUnseen == 0, "a zeroed table is all kUnseen");
  dist_.reset(static_cast<int*>(std::calloc(cells, sizeof(int))));
  if (!dist_) throw std::bad_alloc();
  cells_ = cells;
  closed_.assign((cells + 63) / 64, 0);
  digit_.assign(joints, 0);
  target_.assign(joints, 0);
  goal_cell_ = cellOf(goal.data());
}

PrefixDistance::~PrefixDistance() {
  if (other_) other_->other_ = nullptr;
}

void PrefixDistance::shareChecks(PrefixDistance& other) {
  if (&other == this) return;
  if (!canShareChecks(other)) {
    throw std::invalid_argument(
        "PrefixDistance::shareChecks: the two cover different lattices, checkers or joints");
  }
  if (other_) other_->other_ = nullptr;
  if (other.other_) other.other_->other_ = nullptr;
  other_ = &other;
  other.other_ = this;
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

void PrefixDistance::open(std::uint32_t cell, int f) {
  const auto at = static_cast<std::size_t>(f);
  if (at >= buckets_.size()) buckets_.resize(at + 1);
  std::vector<std::uint32_t>& bucket = buckets_[at];
  const std::size_t before = bucket.capacity();
  bucket.push_back(cell);
  open_slots_ += bucket.capacity() - before;
}

void PrefixDistance::discover(std::uint32_t cell, int distance, int heuristic) {
  // q_ holds the cell's values: check its links alone (the later joints' values do not
  // matter to them, so they stay 0). The other distance may have checked it already.
  const int known = other_ ? other_->dist(cell) : kUnseen;
  bool blocked;
  if (known != kUnseen) {
    blocked = known == kBlocked;
  } else {
    ++prefix_checks_;
    blocked = checker_.isPrefixColliding(q_.data(), joints_);
  }
  if (blocked) {
    setDist(cell, kBlocked);
  } else {
    setDist(cell, distance);
    open(cell, distance + heuristic);
  }
}

void PrefixDistance::loadCell(std::uint32_t cell) {
  for (std::size_t i = 0; i < joints_; ++i) {
    // Exact for every 32-bit cell (Lemire, Kaser, Kurz, "Faster remainder by direct
    // computation", 2019); a joint with one value has no such inverse.
    const auto quotient =
        size_[i] == 1
            ? cell
            : static_cast<std::uint32_t>((static_cast<Uint128>(inverse_[i]) * cell) >> 64);
    digit_[i] = cell - quotient * size_[i];
    cell = quotient;
    q_[i] = lattice_.toRadians(i, static_cast<int>(digit_[i]) + lattice_.minIndex(i));
  }
}

bool PrefixDistance::expandNext() {
  std::uint32_t cell;
  while (true) {
    while (min_f_ < buckets_.size() && buckets_[min_f_].empty()) {
      open_slots_ -= buckets_[min_f_].capacity();
      std::vector<std::uint32_t>().swap(buckets_[min_f_]);
      ++min_f_;
    }
    if (min_f_ == buckets_.size()) return false;
    cell = buckets_[min_f_].back();
    buckets_[min_f_].pop_back();
    // Listed again with a smaller distance, it was closed from that listing.
    if (!closed(cell)) break;
  }
  closed_[cell / 64] |= std::uint64_t{1} << (cell % 64);
  // The lattice's unit moves (Lattice::applyAction) on cell indices: joint i's value is the
  // cell's digit i in the mixed radix of the joints' sizes.
  const int next = dist(cell) + 1;
  loadCell(cell);
  const int h = heuristicAtDigits();
  for (std::size_t i = 0; i < joints_; ++i) {
    const std::uint32_t size = size_[i], stride = stride_[i], digit = digit_[i];
    auto visit = [&](std::uint32_t value) {
      const std::uint32_t neighbour = cell + value * stride - digit * stride;
      const int known = dist(neighbour);
      const int heuristic = h - jointMoves(i, digit) + jointMoves(i, value);
      if (known == kUnseen) {
        q_[i] = lattice_.toRadians(i, static_cast<int>(value) + lattice_.minIndex(i));
        discover(neighbour, next, heuristic);
      } else if (next < known) {  // free, open (a closed cell's distance is final)
        setDist(neighbour, next);
        open(neighbour, next + heuristic);
      }
    };
    if (digit + 1 < size) {
      visit(digit + 1);
    } else if (wraps_[i]) {
      visit(0);
    }
    if (digit > 0) {
      visit(digit - 1);
    } else if (wraps_[i]) {
      visit(size - 1);
    }
    q_[i] = lattice_.toRadians(i, static_cast<int>(digit) + lattice_.minIndex(i));
  }
  return true;
}

int PrefixDistance::distance(const int* config, const std::function<bool()>& stop) {
  const std::uint32_t cell = cellOf(config);
  if (!started_) {
    started_ = true;
    loadCell(cell);
    target_ = digit_;
    loadCell(goal_cell_);
    discover(goal_cell_, 0, heuristicAtDigits());
  }
  // A* with a consistent heuristic: a cell's distance is final when it is closed. A
  // blocked cell is known as such once seen.
  while (!closed(cell) && dist(cell) != kBlocked) {
    if (until_poll_ == 0) {
      if (stop && stop()) return kStopped;
      until_poll_ = kCellsPerStopPoll;
    }
    if (!expandNext()) break;
    --until_poll_;
  }
  return closed(cell) ? dist(cell) : kUnreachable;
}

}  // namespace mpm
