#include "mpm/bridge/motion_validator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <random>

#include "bridge_test.h"
#include "mjcf.h"
#include "mpm/bridge/state_validity_checker.h"
#include "mpm/lattice/lattice_problem.h"
#include "mpm/mujoco/collision_checker.h"

namespace mpm::bridge {
namespace {

namespace ob = ompl::base;
using mpm::test::planarArm;
using mpm::test::sphere;

// Our checker, recording the joint values of every state it is asked about.
class RecordingChecker : public ob::StateValidityChecker {
 public:
  RecordingChecker(const ob::SpaceInformationPtr& si, std::shared_ptr<const mujoco::Scene> scene)
      : ob::StateValidityChecker(si), inner_(si, std::move(scene)) {}
  bool isValid(const ob::State* state) const override {
    std::lock_guard<std::mutex> lock(mutex_);
    asked_.push_back(toJoints(*si_->getStateSpace(), state));
    return inner_.isValid(state);
  }
  std::vector<std::vector<double>> asked() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return asked_;
  }

 private:
  MujocoStateValidityChecker inner_;
  mutable std::mutex mutex_;
  mutable std::vector<std::vector<double>> asked_;
};

class MotionValidatorTest : public test::BridgeTest {
 protected:
  // A 2-link arm (links of 1) with `obstacles`, our checker and validator.
  ob::SpaceInformationPtr arm(const std::string& obstacles) {
    scene_ = inlineScene(planarArm(2, 1.0, obstacles));
    return makeSpaceInformation(scene_);
  }
  static MujocoMotionValidator& validator(const ob::SpaceInformationPtr& si) {
    return *std::static_pointer_cast<MujocoMotionValidator>(si->getMotionValidator());
  }
  std::shared_ptr<const mujoco::Scene> scene_;
};

TEST_F(MotionValidatorTest, ChecksPerStepAndMaxStepAreOneSetting) {
  const auto si = makeSpaceInformation(defaultScene());
  MujocoMotionValidator& v = validator(si);
  EXPECT_DOUBLE_EQ(v.getMaxStep(), 2 * M_PI / 256 / 8);  // the default: C = 8 at 256 units
  EXPECT_DOUBLE_EQ(v.getChecksPerStep(256), 8.0);
  v.setChecksPerStep(4, 64);
  EXPECT_DOUBLE_EQ(v.getMaxStep(), 2 * M_PI / 64 / 4);
  EXPECT_DOUBLE_EQ(v.getChecksPerStep(64), 4.0);
  EXPECT_DOUBLE_EQ(v.getChecksPerStep(128), 2.0);  // the same step on a finer lattice
  v.setMaxStep(2 * M_PI / 256 / 16);
  EXPECT_DOUBLE_EQ(v.getChecksPerStep(256), 16.0);
  EXPECT_THROW(v.setMaxStep(0.0), std::invalid_argument);
  EXPECT_THROW(v.setMaxStep(std::nan("")), std::invalid_argument);
  EXPECT_THROW(v.setChecksPerStep(0, 256), std::invalid_argument);
  EXPECT_THROW(v.setChecksPerStep(8, 0), std::invalid_argument);
}

// A unit move of the lattice is checked at exactly the configurations the lattice layer
// checks, t / C of the move for t = 1..C, the short way round across the wrap as well.
TEST_F(MotionValidatorTest, UnitMoveIsCheckedAtTheLatticeConfigurations) {
  const auto scene = inlineScene(planarArm(2, 1.0, ""));
  const auto si = std::make_shared<ob::SpaceInformation>(makeStateSpace(*scene));
  auto recorder = std::make_shared<RecordingChecker>(si, scene);
  si->setStateValidityChecker(recorder);
  auto v = std::make_shared<MujocoMotionValidator>(si);
  si->setMotionValidator(v);
  si->setup();
  constexpr int kUnits = 16, kChecks = 4;
  const double delta = 2 * M_PI / kUnits;
  v->setChecksPerStep(kChecks, kUnits);
  for (int from : {0, 3, 7}) {  // 7 -> 8 wraps to -8
    auto s1 = state(si, {from * delta, 0.25});
    auto s2 = state(si, {(from + 1) * delta, 0.25});
    const std::size_t before = recorder->asked().size();
    EXPECT_EQ(v->stateCount(s1.get(), s2.get()), static_cast<unsigned int>(kChecks));
    EXPECT_TRUE(v->checkMotion(s1.get(), s2.get()));
    auto asked = recorder->asked();
    std::vector<double> joint1;
    for (std::size_t k = before; k < asked.size(); ++k) {
      EXPECT_NEAR(asked[k][1], 0.25, 1e-12);
      // Unwrapped relative to the start of the move.
      joint1.push_back(from * delta + std::remainder(asked[k][0] - from * delta, 2 * M_PI));
    }
    std::sort(joint1.begin(), joint1.end());
    ASSERT_EQ(joint1.size(), static_cast<std::size_t>(kChecks)) << "from " << from;
    for (int t = 1; t <= kChecks; ++t) {
      EXPECT_NEAR(joint1[t - 1], from * delta + delta * t / kChecks, 1e-12) << "from " << from;
    }
  }
}

// The constructed case of the lattice layer's own test: at 16 units per turn the tip sweeps
// 0.75 between lattice values, and a small ball halfway through the move is found with two
// checks or more and missed with one; a ball a quarter of the way with four or more. The
// validator and the lattice layer agree at every resolution.
TEST_F(MotionValidatorTest, ThinObstacleIsFoundAtEightChecksAndMissedAtOne) {
  const double delta = 2 * M_PI / 16;
  const double r = 1.9;
  for (double fraction : {0.5, 0.25}) {
    const double a = delta * fraction;
    const auto si = arm(sphere("pin", r * std::cos(a), r * std::sin(a), 0.12));
    auto s1 = state(si, {0.0, 0.0});
    auto s2 = state(si, {delta, 0.0});
    ASSERT_TRUE(si->isValid(s1.get()));
    ASSERT_TRUE(si->isValid(s2.get()));
    mujoco::CollisionChecker checker(scene_);
    const Lattice lattice(16, scene_->jointRanges());
    for (int checks : {1, 2, 4, 8}) {
      validator(si).setChecksPerStep(checks, 16);
      const bool expected = fraction == 0.5 ? checks < 2 : checks < 4;
      std::pair<ob::State*, double> last(nullptr, 0.0);
      EXPECT_EQ(si->checkMotion(s1.get(), s2.get()), expected) << checks << " checks";
      EXPECT_EQ(si->checkMotion(s1.get(), s2.get(), last), expected) << checks << " checks";
      LatticeProblemOptions options;
      options.checks_per_step = checks;
      LatticeProblem problem(lattice, checker, ConfigurationGoal{{1, 0}}, options, 1.0);
      const int start[2] = {0, 0};
      EXPECT_EQ(problem.isMoveFree(start, 0), expected) << checks << " checks (lattice)";
    }
  }
}

TEST_F(MotionValidatorTest, LastValidContract) {
  // The straight arm turning about the base from 0 to 1 rad sweeps through the ball.
  const auto si = arm(sphere("ball", 1.5 * std::cos(0.5), 1.5 * std::sin(0.5), 0.2));
  const auto& space = *si->getStateSpace();
  auto s1 = state(si, {0.0, 0.0});
  auto s2 = state(si, {1.0, 0.0});
  const unsigned int n = validator(si).stateCount(s1.get(), s2.get());
  ASSERT_EQ(n, static_cast<unsigned int>(std::ceil(1.0 / validator(si).getMaxStep())));

  ob::ScopedState<> last_state(si);
  std::pair<ob::State*, double> last(last_state.get(), -1.0);
  EXPECT_FALSE(si->checkMotion(s1.get(), s2.get(), last));
  EXPECT_GE(last.second, 0.0);
  EXPECT_LT(last.second, 1.0);
  // The last valid state is the one at lastValid.second, valid, and the next check is not.
  ob::ScopedState<> expected(si), next(si);
  space.interpolate(s1.get(), s2.get(), last.second, expected.get());
  EXPECT_LT(si->distance(last_state.get(), expected.get()), 1e-12);
  EXPECT_TRUE(si->isValid(last_state.get()));
  space.interpolate(s1.get(), s2.get(), last.second + 1.0 / n, next.get());
  EXPECT_FALSE(si->isValid(next.get()));
  const double k = last.second * n;
  EXPECT_NEAR(k, std::round(k), 1e-9);  // on the grid of checked states

  // No state asked for: the time alone.
  std::pair<ob::State*, double> time_only(nullptr, -1.0);
  EXPECT_FALSE(si->checkMotion(s1.get(), s2.get(), time_only));
  EXPECT_DOUBLE_EQ(time_only.second, last.second);

  // On success nothing is touched.
  auto free_end = state(si, {-0.5, 0.0});
  ob::ScopedState<> untouched(si);
  copyFromJoints(space, {2.5, -2.5}, untouched.get());
  std::pair<ob::State*, double> keep(untouched.get(), 42.0);
  EXPECT_TRUE(si->checkMotion(s1.get(), free_end.get(), keep));
  EXPECT_EQ(keep.second, 42.0);
  EXPECT_EQ(toJoints(space, untouched.get()), (std::vector<double>{2.5, -2.5}));

  // When the first checked state is already invalid, the last valid state is s1 itself.
  double lo = 0.0, hi = 0.5;  // valid at lo, invalid at hi: bisect to the contact angle
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2;
    (si->isValid(state(si, {mid, 0.0}).get()) ? lo : hi) = mid;
  }
  auto before = state(si, {lo - 1e-4, 0.0});
  auto after = state(si, {hi + 1e-4, 0.0});
  ASSERT_EQ(validator(si).stateCount(before.get(), after.get()), 1u);
  std::pair<ob::State*, double> at_start(last_state.get(), -1.0);
  EXPECT_FALSE(si->checkMotion(before.get(), after.get(), at_start));
  EXPECT_EQ(at_start.second, 0.0);
  EXPECT_EQ(toJoints(space, last_state.get()), toJoints(space, before.get()));
}

TEST_F(MotionValidatorTest, CountersCountEveryMotion) {
  const auto si = arm(sphere("ball", 1.5 * std::cos(0.5), 1.5 * std::sin(0.5), 0.2));
  auto s1 = state(si, {0.0, 0.0});
  auto blocked = state(si, {1.0, 0.0});
  auto free_end = state(si, {-0.5, 0.0});
  const auto& v = *si->getMotionValidator();
  EXPECT_EQ(v.getCheckedMotionCount(), 0u);
  std::pair<ob::State*, double> last(nullptr, 0.0);
  EXPECT_TRUE(si->checkMotion(s1.get(), free_end.get()));
  EXPECT_TRUE(si->checkMotion(s1.get(), free_end.get(), last));
  EXPECT_TRUE(si->checkMotion(free_end.get(), s1.get()));
  EXPECT_FALSE(si->checkMotion(s1.get(), blocked.get()));
  EXPECT_FALSE(si->checkMotion(s1.get(), blocked.get(), last));
  EXPECT_EQ(v.getValidMotionCount(), 3u);
  EXPECT_EQ(v.getInvalidMotionCount(), 2u);
  EXPECT_DOUBLE_EQ(v.getValidMotionFraction(), 0.6);  // Benchmark's "valid segment fraction"
  si->getMotionValidator()->resetMotionCounter();
  EXPECT_EQ(v.getCheckedMotionCount(), 0u);
}

TEST_F(MotionValidatorTest, WrappingMotionsGoTheShortWay) {
  // Only the long way round, through +y, would meet the ball.
  const auto si = arm(sphere("ball", 0.0, 1.5, 0.2));
  auto s1 = state(si, {3.0, 0.0});
  auto s2 = state(si, {-3.0, 0.0});
  EXPECT_TRUE(si->checkMotion(s1.get(), s2.get()));
  const double step = validator(si).getMaxStep();
  EXPECT_EQ(validator(si).stateCount(s1.get(), s2.get()),
            static_cast<unsigned int>(std::ceil((2 * M_PI - 6.0) / step)));
  // The real (limited) joint has no short way: 3 -> -3 is 6 rad.
  auto e1 = state(si, {M_PI / 2 + 0.6, 3.0});
  auto e2 = state(si, {M_PI / 2 + 0.6, -3.0});
  EXPECT_EQ(validator(si).stateCount(e1.get(), e2.get()),
            static_cast<unsigned int>(std::ceil(6.0 / step)));
}

TEST_F(MotionValidatorTest, ValidSegmentCountFactorRefinesTheChecks) {
  const auto si = makeSpaceInformation(defaultScene());
  auto s1 = state(si, {0.0, 0.0});
  auto s2 = state(si, {0.1, -0.05});
  const unsigned int n = validator(si).stateCount(s1.get(), s2.get());
  EXPECT_EQ(n, static_cast<unsigned int>(std::ceil(0.1 / validator(si).getMaxStep())));
  si->getStateSpace()->setValidSegmentCountFactor(4);  // what Benchmark's strict check does
  EXPECT_EQ(validator(si).stateCount(s1.get(), s2.get()), 4 * n);
  si->getStateSpace()->setValidSegmentCountFactor(1);
}

namespace certified {

// Random motions of a scene, checked sampled and certified: the same answers, the same
// last valid states, and fewer configurations checked when certified (where the checker
// bounds distances).
struct Tally {
  int valid = 0, invalid = 0;
  std::uint64_t sampled_checks = 0, certified_checks = 0;
};

Tally compareModes(const std::shared_ptr<const mujoco::Scene>& scene, int motions,
                   std::uint_fast32_t seed) {
  SpaceOptions sampled_options, certified_options;
  sampled_options.motion_check = MotionCheck::kSampled;
  certified_options.motion_check = MotionCheck::kCertified;
  const auto sampled = makeSpaceInformation(scene, sampled_options);
  const auto certified = makeSpaceInformation(scene, certified_options);
  const ob::StateSpace& space = *sampled->getStateSpace();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0), move(-1.5, 1.5);
  const std::vector<JointRange> joints = jointRanges(space);
  auto draw = [&] {
    std::vector<double> q(joints.size());
    for (std::size_t j = 0; j < q.size(); ++j) {
      q[j] = joints[j].wraps ? -M_PI + 2 * M_PI * unit(rng)
                             : joints[j].lower + (joints[j].upper - joints[j].lower) * unit(rng);
    }
    return q;
  };
  Tally tally;
  ob::ScopedState<> s1(sampled), s2(sampled), last_s(sampled), last_c(sampled);
  std::uint64_t draws = 0;  // the starts' checks, not the motions'
  for (int m = 0; m < motions; ++m) {
    do {
      copyFromJoints(space, draw(), s1.get());
      ++draws;
    } while (!sampled->isValid(s1.get()));
    std::vector<double> q = toJoints(space, s1.get());
    for (double& v : q) v += move(rng);
    copyFromJoints(space, q, s2.get());  // wrapped, or clamped into a limited joint's range
    const bool plain = sampled->checkMotion(s1.get(), s2.get());
    EXPECT_EQ(certified->checkMotion(s1.get(), s2.get()), plain) << "motion " << m;
    std::pair<ob::State*, double> lv_s(last_s.get(), -1.0), lv_c(last_c.get(), -1.0);
    const bool ordered = sampled->getMotionValidator()->checkMotion(s1.get(), s2.get(), lv_s);
    EXPECT_EQ(certified->getMotionValidator()->checkMotion(s1.get(), s2.get(), lv_c), ordered);
    EXPECT_EQ(ordered, plain);
    EXPECT_EQ(lv_c.second, lv_s.second) << "motion " << m;
    if (!ordered) {
      EXPECT_EQ(toJoints(space, last_c.get()), toJoints(space, last_s.get())) << "motion " << m;
    }
    ++(plain ? tally.valid : tally.invalid);
  }
  auto checks = [](const ob::SpaceInformationPtr& si) {
    return std::static_pointer_cast<MujocoStateValidityChecker>(si->getStateValidityChecker())
        ->pool()
        .collisionChecks();
  };
  tally.sampled_checks = checks(sampled) - draws;
  tally.certified_checks = checks(certified);
  return tally;
}

}  // namespace certified

// Every shipped robot on the shipped maps, and the shipped scenes: certified motions are
// sampled motions, state for state, and the native checker's certificates save checks.
TEST_F(MotionValidatorTest, CertifiedEqualsSampledOnEveryShippedScene) {
  std::vector<mujoco::SceneSource> sources;
  for (const char* file : {"default.xml", "arm3_experiment.xml", "arm4_experiment.xml"}) {
    sources.push_back(mujoco::SceneSource::fromFile(scenePath(file)));
  }
  for (const char* robot : {"arm2", "arm2_cylinder", "arm3", "arm3_cylinder", "arm3_cylinder_paper",
                            "arm4", "arm4_cylinder"}) {
    for (const char* map : {"experiment", "random_boxes", "random_balls", "table"}) {
      sources.push_back(
          mujoco::SceneSource::fromParts(scenePath(std::string("robots/") + robot + ".xml"),
                                         scenePath(std::string("maps/") + map + ".xml")));
    }
  }
  std::uint_fast32_t seed = 1;
  for (const auto& source : sources) {
    SCOPED_TRACE(source.describe());
    const auto scene = mujoco::Scene::load(source);
    const certified::Tally t = certified::compareModes(scene, 150, seed++);
    EXPECT_GT(t.valid, 0);
    EXPECT_GT(t.invalid, 0);
    if (mujoco::chooseChecker(*scene).used == mujoco::CheckerKind::kNative) {
      EXPECT_LT(t.certified_checks, t.sampled_checks);
    } else {
      EXPECT_EQ(t.certified_checks, t.sampled_checks);  // MuJoCo's bounds no distance
    }
  }
}

// The spatial arms on the 3D maps: MuJoCo's checker bounds no distance, so the certified
// validator samples every state, as the sampled one does, and answers the same.
TEST_F(MotionValidatorTest, CertifiedEqualsSampledOnTheSpatialScenes) {
  std::uint_fast32_t seed = 100;
  for (const char* arm : {"ur5e", "panda"}) {
    for (const char* map : {"table", "shelf", "cage", "box"}) {
      const std::string file = std::string(arm) + "_" + map + ".xml";
      SCOPED_TRACE(file);
      const auto scene = mujoco::Scene::load(mujoco::SceneSource::fromFile(scenePath(file)));
      ASSERT_EQ(mujoco::chooseChecker(*scene).used, mujoco::CheckerKind::kMujoco);
      const certified::Tally t = certified::compareModes(scene, 40, seed++);
      EXPECT_GT(t.valid, 0);
      EXPECT_GT(t.invalid, 0);
      EXPECT_EQ(t.certified_checks, t.sampled_checks);
    }
  }
}

}  // namespace
}  // namespace mpm::bridge
