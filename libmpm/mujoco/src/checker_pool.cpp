#include "mpm/mujoco/checker_pool.h"

#include <thread>

namespace mpm::mujoco {

// A cache line each: threads on different slots do not share their flags' line.
struct alignas(64) CheckerPool::Slot {
  std::atomic<bool> leased{false};
  std::unique_ptr<ArmChecker> checker;  // touched only by the slot's holder
  // The checker's count, published when a lease ends, for collisionChecks().
  std::atomic<std::uint64_t> checks{0};
};

namespace {

// The slot a thread tried first last time: different threads start at different slots.
std::size_t& preferredSlot() {
  static std::atomic<std::size_t> next{0};
  thread_local std::size_t slot = next.fetch_add(1, std::memory_order_relaxed);
  return slot;
}

}  // namespace

CheckerPool::CheckerPool(std::shared_ptr<const Scene> scene, CheckerKind requested)
    : scene_(std::move(scene)),
      choice_(chooseChecker(*scene_, requested)),
      slots_(std::make_unique<Slot[]>(kSlots)) {}

CheckerPool::~CheckerPool() = default;

CheckerPool::Lease::Lease(const CheckerPool& pool) : pool_(pool), slot_(kSlots) {
  std::size_t& preferred = preferredSlot();
  for (std::size_t k = 0; k < kSlots; ++k) {
    const std::size_t i = (preferred + k) % kSlots;
    Slot& slot = pool.slots_[i];
    // A plain load first: a leased slot's line is not written by every thread passing by.
    if (slot.leased.load(std::memory_order_relaxed) ||
        slot.leased.exchange(true, std::memory_order_acquire)) {
      continue;
    }
    if (!slot.checker) slot.checker = makeArmChecker(pool.scene_, pool.choice_.used);
    preferred = i;
    slot_ = i;
    checker_ = slot.checker.get();
    return;
  }
  own_ = makeArmChecker(pool.scene_, pool.choice_.used);
  checker_ = own_.get();
}

CheckerPool::Lease::~Lease() {
  if (slot_ == kSlots) {
    pool_.own_checks_.fetch_add(own_->collisionChecks(), std::memory_order_relaxed);
    return;
  }
  Slot& slot = pool_.slots_[slot_];
  slot.checks.store(checker_->collisionChecks(), std::memory_order_relaxed);
  slot.leased.store(false, std::memory_order_release);
}

std::uint64_t CheckerPool::collisionChecks() const {
  std::uint64_t total = own_checks_.load(std::memory_order_relaxed);
  for (std::size_t i = 0; i < kSlots; ++i)
    total += slots_[i].checks.load(std::memory_order_relaxed);
  return total;
}

}  // namespace mpm::mujoco
