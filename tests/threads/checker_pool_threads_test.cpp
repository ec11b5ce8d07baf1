// mpm::mujoco::CheckerPool from 2 and 8 threads: collision answers and end-effector
// positions exactly as one thread gets them.
#include <gtest/gtest.h>

#include <array>
#include <random>

#include "ask_from_threads.h"
#include "mjcf.h"
#include "mpm/mujoco/checker_pool.h"
#include "mujoco_fixture.h"

namespace mpm::mujoco {
namespace {

class CheckerPoolThreadsTest : public test::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    scene_ = Scene::load(SceneSource::fromString(test::planarArm(
        3, 2.0 / 3, test::sphere("a", 1.0, 0.5, 0.3) + test::box("b", -0.8, -0.8, 0.2, 0.3))));
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    configs_.resize(1500);
    for (auto& c : configs_) c = {angle(rng), angle(rng), angle(rng)};
  }
  std::shared_ptr<const Scene> scene_;
  std::vector<std::array<double, 3>> configs_;
};

TEST_F(CheckerPoolThreadsTest, CollisionAnswersAreTheOneThreadAnswers) {
  const CheckerPool pool(scene_);
  const std::function<char(std::size_t)> ask = [&](std::size_t i) {
    return static_cast<char>(pool.isColliding(configs_[i].data()));
  };
  const auto expected = test::askFromOneThread(configs_.size(), ask);
  int colliding = 0;
  for (char c : expected) colliding += c;
  ASSERT_GT(colliding, 100);
  ASSERT_LT(colliding, 1400);
  for (int threads : test::kThreadCounts) {
    const auto answers = test::askFromThreads(threads, configs_.size(), ask);
    for (int t = 0; t < threads; ++t) EXPECT_EQ(answers[t], expected) << threads << " threads";
  }
}

TEST_F(CheckerPoolThreadsTest, EndEffectorsAreTheOneThreadPositions) {
  const CheckerPool pool(scene_);
  // Collision queries in between, so that each borrowed mjData holds another state when
  // it is asked for a position.
  const std::function<std::array<double, 3>(std::size_t)> ask = [&](std::size_t i) {
    pool.isColliding(configs_[(i + 1) % configs_.size()].data());
    return pool.endEffector(configs_[i].data());
  };
  const auto expected = test::askFromOneThread(configs_.size(), ask);
  for (int threads : test::kThreadCounts) {
    const auto answers = test::askFromThreads(threads, configs_.size(), ask);
    for (int t = 0; t < threads; ++t) EXPECT_EQ(answers[t], expected) << threads << " threads";
  }
}

}  // namespace
}  // namespace mpm::mujoco
