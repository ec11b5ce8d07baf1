#include "mpm/mujoco/checker_pool.h"

#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "mjcf.h"
#include "mpm/mujoco/collision_checker.h"
#include "mujoco_fixture.h"

namespace mpm::mujoco {
namespace {

class CheckerPoolTest : public test::MujocoTest {};

// Several threads asking at once get exactly the single-threaded answers of MuJoCo, from
// either kind of checker.
TEST_F(CheckerPoolTest, ThreadsAgreeWithOneThread) {
  auto scene = Scene::load(SceneSource::fromString(test::planarArm(
      3, 2.0 / 3, test::sphere("a", 1.0, 0.5, 0.3) + test::box("b", -0.8, -0.8, 0.2, 0.3))));
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::vector<std::array<double, 3>> configs(3000);
  for (auto& c : configs) c = {angle(rng), angle(rng), angle(rng)};
  CollisionChecker single(scene);
  std::vector<char> expected;
  int colliding = 0;
  for (auto& c : configs) {
    expected.push_back(single.isColliding(c.data()));
    colliding += expected.back();
  }
  ASSERT_GT(colliding, 100);
  ASSERT_LT(colliding, 2900);

  for (const CheckerKind kind : {CheckerKind::kNative, CheckerKind::kMujoco}) {
    const CheckerPool pool(scene, kind);
    EXPECT_EQ(pool.choice().used, kind);
    for (int threads : {2, 8}) {
      std::vector<std::vector<char>> answers(threads, std::vector<char>(configs.size()));
      std::vector<std::thread> workers;
      for (int t = 0; t < threads; ++t) {
        workers.emplace_back([&, t] {
          // Each thread walks the list from a different place so that the same configuration
          // is asked from several threads at about the same time.
          for (std::size_t k = 0; k < configs.size(); ++k) {
            const std::size_t i = (k + t * 97) % configs.size();
            answers[t][i] = pool.isColliding(configs[i].data());
          }
        });
      }
      for (auto& w : workers) w.join();
      for (int t = 0; t < threads; ++t) {
        EXPECT_EQ(answers[t], expected) << threads << " threads, " << toString(kind);
      }
    }
    EXPECT_EQ(pool.collisionChecks(), (2 + 8) * configs.size());
  }
}

// More threads than slots: the leases past the slots get checkers of their own, with the
// same answers, and every check is counted.
TEST_F(CheckerPoolTest, MoreLeasesThanSlots) {
  auto scene = Scene::load(
      SceneSource::fromString(test::planarArm(2, 1.0, test::sphere("a", 1.0, 0.2, 0.3))));
  const CheckerPool pool(scene);
  std::vector<std::unique_ptr<CheckerPool::Lease>> held;
  for (std::size_t i = 0; i < CheckerPool::kSlots + 3; ++i) {
    held.push_back(std::make_unique<CheckerPool::Lease>(pool));
  }
  CollisionChecker single(scene);
  const double free[2] = {M_PI, 0.0}, hit[2] = {0.0, 0.0};
  ASSERT_FALSE(single.isColliding(free));
  ASSERT_TRUE(single.isColliding(hit));
  for (auto& lease : held) {
    EXPECT_FALSE((*lease)->isColliding(free));
    EXPECT_TRUE((*lease)->isColliding(hit));
  }
  held.clear();
  EXPECT_EQ(pool.collisionChecks(), 2 * (CheckerPool::kSlots + 3));
  EXPECT_FALSE(pool.isColliding(free));
}

// Which checker a scene gets, and why the native one was refused.
TEST_F(CheckerPoolTest, NamesTheCheckerThatRuns) {
  auto planar = Scene::load(SceneSource::fromString(test::planarArm(2, 1.0, "")));
  EXPECT_EQ(chooseChecker(*planar).describe(), "native");
  EXPECT_EQ(chooseChecker(*planar, CheckerKind::kMujoco).describe(), "mujoco");
  EXPECT_EQ(checkerKindFromName("mujoco"), CheckerKind::kMujoco);
  EXPECT_THROW(checkerKindFromName("fcl"), std::invalid_argument);
}

}  // namespace
}  // namespace mpm::mujoco
