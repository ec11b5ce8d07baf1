// The OMPL bridge's MujocoStateValidityChecker and MujocoMotionValidator, shared by 2 and 8
// threads as OMPL's multi-threaded planners share them: every answer exactly as one thread
// gets it, on fixed random states of the default scene.
#include <gtest/gtest.h>

#include <random>

#include "ask_from_threads.h"
#include "bridge_test.h"
#include "mpm/bridge/motion_validator.h"
#include "mpm/bridge/state_validity_checker.h"

namespace mpm::bridge {
namespace {

namespace ob = ompl::base;

class ValidityThreadsTest : public test::BridgeTest {
 protected:
  void SetUp() override {
    BridgeTest::SetUp();
    si_ = makeSpaceInformation(defaultScene());
  }
  // `count` states, uniform over the default arm's joint space (both joints span 2 pi).
  std::vector<ob::ScopedState<>> randomStates(int count, unsigned seed) const {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    std::vector<ob::ScopedState<>> out;
    for (int k = 0; k < count; ++k) out.push_back(state(si_, {angle(rng), angle(rng)}));
    return out;
  }
  ob::SpaceInformationPtr si_;
};

TEST_F(ValidityThreadsTest, StateValidityIsTheOneThreadAnswer) {
  const auto states = randomStates(2000, 3);
  const ob::StateValidityChecker& checker = *si_->getStateValidityChecker();
  ASSERT_NE(dynamic_cast<const MujocoStateValidityChecker*>(&checker), nullptr);
  const std::function<char(std::size_t)> ask = [&](std::size_t i) {
    return static_cast<char>(checker.isValid(states[i].get()));
  };
  const auto expected = mpm::test::askFromOneThread(states.size(), ask);
  int valid = 0;
  for (char v : expected) valid += v;
  ASSERT_GT(valid, 200);  // both answers are common: a wrong one would show
  ASSERT_LT(valid, 1800);
  for (int threads : mpm::test::kThreadCounts) {
    const auto answers = mpm::test::askFromThreads(threads, states.size(), ask);
    for (int t = 0; t < threads; ++t) EXPECT_EQ(answers[t], expected) << threads << " threads";
  }
}

// What checkMotion tells about one motion: whether it is valid, and if not, where the last
// valid state is (its time and joint values).
struct MotionAnswer {
  bool valid = false;
  double last_valid_time = -1.0;
  std::vector<double> last_valid;
  bool operator==(const MotionAnswer& o) const {
    return valid == o.valid && last_valid_time == o.last_valid_time && last_valid == o.last_valid;
  }
};

std::ostream& operator<<(std::ostream& out, const MotionAnswer& a) {
  out << (a.valid ? "valid" : "invalid") << " t=" << a.last_valid_time << " q=";
  for (double v : a.last_valid) out << v << " ";
  return out;
}

TEST_F(ValidityThreadsTest, MotionValidityIsTheOneThreadAnswer) {
  // Motions of up to 0.6 rad per joint (up to ~200 checks each) from valid states.
  std::vector<ob::ScopedState<>> from, to;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> step(-0.6, 0.6);
  for (const auto& s : randomStates(1200, 7)) {
    if (!si_->isValid(s.get())) continue;
    const auto q = toJoints(*si_->getStateSpace(), s.get());
    from.push_back(s);
    to.push_back(state(si_, {q[0] + step(rng), q[1] + step(rng)}));
    if (from.size() == 300) break;
  }
  ASSERT_EQ(from.size(), 300u);
  ob::MotionValidator& validator = *si_->getMotionValidator();
  ASSERT_NE(dynamic_cast<const MujocoMotionValidator*>(&validator), nullptr);
  const std::function<MotionAnswer(std::size_t)> ask = [&](std::size_t i) {
    MotionAnswer a;
    ob::ScopedState<> last(si_);
    std::pair<ob::State*, double> last_valid(last.get(), -1.0);
    a.valid = validator.checkMotion(from[i].get(), to[i].get(), last_valid);
    if (validator.checkMotion(from[i].get(), to[i].get()) != a.valid) {
      a.last_valid_time = -2.0;  // the two overloads disagree: never the expected answer
    } else if (!a.valid) {
      a.last_valid_time = last_valid.second;
      a.last_valid = toJoints(*si_->getStateSpace(), last.get());
    }
    return a;
  };
  const auto expected = mpm::test::askFromOneThread(from.size(), ask);
  int valid = 0;
  for (const auto& a : expected) {
    ASSERT_NE(a.last_valid_time, -2.0);
    valid += a.valid;
  }
  ASSERT_GT(valid, 30);
  ASSERT_LT(valid, 270);
  for (int threads : mpm::test::kThreadCounts) {
    validator.resetMotionCounter();
    const auto answers = mpm::test::askFromThreads(threads, from.size(), ask);
    for (int t = 0; t < threads; ++t) EXPECT_EQ(answers[t], expected) << threads << " threads";
    // Each question asks both overloads: no count lost between the threads.
    EXPECT_EQ(validator.getCheckedMotionCount(), 2u * threads * from.size());
    EXPECT_EQ(validator.getValidMotionCount(), 2u * threads * valid);
  }
}

}  // namespace
}  // namespace mpm::bridge
