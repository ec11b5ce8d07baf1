#pragma once
// Thread-safe collision queries on one shared Scene, for OMPL's validity checkers, motion
// validators and goal samplers, which any number of planner threads call at once. Each
// query leases an ArmChecker (its own scratch: MuJoCo's mjData, the native checker's poses
// and memos) of the kind the pool was made with, so every planner of a run asks the same
// checker.
//
// The hot path takes no lock: a pool keeps a fixed row of slots, each a checker and an
// atomic flag, and a thread tries the slot it used last first (its memo of the last query
// then serves it, as one thread's consecutive queries are near each other). A slot's
// checker is made by the first thread that leases it; when every slot is leased (more
// threads than slots), a lease makes a checker of its own for the query.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "mpm/lattice/arm_checker.h"
#include "mpm/mujoco/arm_checker_factory.h"
#include "mpm/mujoco/scene.h"

namespace mpm::mujoco {

class CheckerPool {
 public:
  /// Slots, hence threads served without making a checker per query.
  static constexpr std::size_t kSlots = 64;

  explicit CheckerPool(std::shared_ptr<const Scene> scene,
                       CheckerKind requested = CheckerKind::kNative);
  ~CheckerPool();
  CheckerPool(const CheckerPool&) = delete;
  CheckerPool& operator=(const CheckerPool&) = delete;

  /// One checker for the caller alone until the lease ends: for a run of queries (a
  /// motion's samples, a whole search) at one lease's cost.
  class Lease {
   public:
    explicit Lease(const CheckerPool& pool);
    ~Lease();
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    ArmChecker& operator*() const { return *checker_; }
    ArmChecker* operator->() const { return checker_; }

   private:
    const CheckerPool& pool_;
    std::size_t slot_;  // kSlots: the checker is the lease's own
    ArmChecker* checker_;
    std::unique_ptr<ArmChecker> own_;
  };
  Lease lease() const { return Lease(*this); }

  bool isColliding(const double* q) const { return lease()->isColliding(q); }
  std::array<double, 3> endEffector(const double* q) const { return lease()->endEffector(q); }
  EndEffectorPose endEffectorPose(const double* q) const { return lease()->endEffectorPose(q); }

  /// The checker every lease gets, and why the native one was refused, if it was.
  const CheckerChoice& choice() const { return choice_; }
  const Scene& scene() const { return *scene_; }
  std::shared_ptr<const Scene> scenePtr() const { return scene_; }
  /// isColliding() calls of all the pool's checkers so far (leases' own included). Exact
  /// when no lease is held; read while queries run, it may miss the running ones.
  std::uint64_t collisionChecks() const;

 private:
  struct Slot;
  std::shared_ptr<const Scene> scene_;
  CheckerChoice choice_;
  std::unique_ptr<Slot[]> slots_;
  mutable std::atomic<std::uint64_t> own_checks_{0};  // of leases' own checkers, once ended
};

}  // namespace mpm::mujoco
