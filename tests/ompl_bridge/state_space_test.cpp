#include "mpm/bridge/state_space.h"

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <cmath>

#include "bridge_test.h"
#include "mjcf.h"
#include "mpm/bridge/joint_projection.h"
#include "mpm/bridge/motion_validator.h"
#include "mpm/bridge/state_validity_checker.h"

namespace mpm::bridge {
namespace {

namespace ob = ompl::base;

class StateSpaceTest : public test::BridgeTest {};

// KPIECE1, SBL and STRIDE need a default projection; ours is the first two joints' values.
TEST_F(StateSpaceTest, TheDefaultProjectionIsTheFirstTwoJoints) {
  const auto scene = inlineScene(mpm::test::planarArm(3, 2.0 / 3, ""));
  const auto space = makeStateSpace(*scene);
  ASSERT_TRUE(space->hasDefaultProjection());
  const auto projection = space->getDefaultProjection();
  projection->setup();
  ASSERT_EQ(projection->getDimension(), 2u);
  const std::vector<double> q = {0.5, -1.25, 2.0};
  ob::State* s = space->allocState();
  copyFromJoints(*space, q, s);
  Eigen::VectorXd p(2);
  projection->project(s, p);
  space->freeState(s);
  EXPECT_EQ(p[0], 0.5);
  EXPECT_EQ(p[1], -1.25);
  // A twentieth of each range: 2 pi for the wrapping base, the limited joint's [-pi, pi].
  ASSERT_EQ(projection->getCellSizes().size(), 2u);
  EXPECT_NEAR(projection->getCellSizes()[0], 2 * M_PI / 20, 1e-12);
  EXPECT_NEAR(projection->getCellSizes()[1], 2 * M_PI / 20, 1e-12);
  EXPECT_EQ(JointProjection(space.get(), 3).getDimension(), 3u);
  EXPECT_THROW(JointProjection(space.get(), 4), std::invalid_argument);
  EXPECT_THROW(JointProjection(nullptr), std::invalid_argument);
}

// OMPL 1.5.2's SO2 interpolation returns exactly pi half way from 3pi/4 to -3pi/4, which
// its own distance() rejects with an assertion that aborts (mpm bench crashed in OMPL's
// B-spline smoothing of a lattice path, arm3_cfg task 17). Our wrapping joints wrap it.
TEST_F(StateSpaceTest, InterpolationStaysWithinTheSo2Bounds) {
  const auto scene = inlineScene(mpm::test::planarArm(3, 2.0 / 3, ""));
  const auto space = makeStateSpace(*scene);
  ob::State* a = space->allocState();
  ob::State* b = space->allocState();
  ob::State* mid = space->allocState();
  copyFromJoints(*space, {0.75 * M_PI, 0.0, 0.0}, a);
  copyFromJoints(*space, {-0.75 * M_PI, 0.0, 0.0}, b);
  space->interpolate(a, b, 0.5, mid);
  EXPECT_TRUE(space->satisfiesBounds(mid));
  EXPECT_EQ(toJoints(*space, mid)[0], -M_PI);
  EXPECT_NEAR(space->distance(a, mid), 0.25 * M_PI, 1e-12);
  // The plain OMPL subspace does return pi there, so the wrapping is what fixes it.
  ob::SO2StateSpace plain;
  ob::State* p = plain.allocState();
  ob::State* q = plain.allocState();
  p->as<ob::SO2StateSpace::StateType>()->value = 0.75 * M_PI;
  q->as<ob::SO2StateSpace::StateType>()->value = -0.75 * M_PI;
  plain.interpolate(p, q, 0.5, p);
  EXPECT_FALSE(plain.satisfiesBounds(p));
  plain.freeState(p);
  plain.freeState(q);
  space->freeState(a);
  space->freeState(b);
  space->freeState(mid);
}

TEST_F(StateSpaceTest, OneSubspacePerJointNamedAfterIt) {
  const auto scene = inlineScene(mpm::test::planarArm(3, 2.0 / 3, ""));
  const auto space = makeStateSpace(*scene);
  auto* compound = space->as<ob::CompoundStateSpace>();
  ASSERT_EQ(compound->getSubspaceCount(), 3u);
  EXPECT_EQ(compound->getSubspace(0)->getName(), "joint1");
  EXPECT_EQ(compound->getSubspace(0)->getType(), ob::STATE_SPACE_SO2);
  for (unsigned int i = 1; i < 3; ++i) {
    EXPECT_EQ(compound->getSubspace(i)->getName(), "joint" + std::to_string(i + 1));
    ASSERT_EQ(compound->getSubspace(i)->getType(), ob::STATE_SPACE_REAL_VECTOR);
    const auto& bounds = compound->getSubspace(i)->as<ob::RealVectorStateSpace>()->getBounds();
    EXPECT_NEAR(bounds.low[0], -M_PI, 1e-9);
    EXPECT_NEAR(bounds.high[0], M_PI, 1e-9);
  }
  // The lattice sees the same joints as it does through the scene.
  const auto ranges = jointRanges(*space);
  const auto expected = scene->jointRanges();
  ASSERT_EQ(ranges.size(), expected.size());
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    EXPECT_EQ(ranges[i].name, expected[i].name);
    EXPECT_EQ(ranges[i].wraps, expected[i].wraps);
    if (!ranges[i].wraps) {
      EXPECT_EQ(ranges[i].lower, expected[i].lower);
      EXPECT_EQ(ranges[i].upper, expected[i].upper);
    }
  }
}

TEST_F(StateSpaceTest, CopiesJointValuesInModelOrder) {
  const auto si = makeSpaceInformation(defaultScene());
  const auto& space = *si->getStateSpace();
  auto s = state(si, {0.25, -1.5});
  EXPECT_EQ(toJoints(space, s.get()), (std::vector<double>{0.25, -1.5}));
  // Bounds are enforced: the wrapping joint is taken modulo 2 pi into [-pi, pi), the
  // limited one clamped.
  auto wrapped = state(si, {M_PI + 0.5, 4.0});
  const auto q = toJoints(space, wrapped.get());
  EXPECT_NEAR(q[0], -M_PI + 0.5, 1e-12);
  EXPECT_NEAR(q[1], M_PI, 1e-9);
  EXPECT_TRUE(si->satisfiesBounds(wrapped.get()));
  auto top = state(si, {M_PI, 0.0});
  EXPECT_NEAR(toJoints(space, top.get())[0], -M_PI, 1e-12);
  EXPECT_THROW(copyFromJoints(space, std::vector<double>{1.0}, s.get()), std::invalid_argument);
}

TEST_F(StateSpaceTest, DistancesAndInterpolationGoTheShortWayOnWrappingJoints) {
  const auto si = makeSpaceInformation(defaultScene());
  const auto& space = *si->getStateSpace();
  auto a = state(si, {3.0, 3.0});
  auto b = state(si, {-3.0, -3.0});
  EXPECT_NEAR(jointDistance(space, a.get(), b.get(), 0), 2 * M_PI - 6.0, 1e-12);
  EXPECT_NEAR(jointDistance(space, a.get(), b.get(), 1), 6.0, 1e-12);
  EXPECT_NEAR(maxJointDistance(space, a.get(), b.get()), 6.0, 1e-12);
  // The compound distance is the L1 sum: the lattice's metric in radians.
  EXPECT_NEAR(si->distance(a.get(), b.get()), 2 * M_PI - 6.0 + 6.0, 1e-12);
  ob::ScopedState<> mid(si);
  space.interpolate(a.get(), b.get(), 0.5, mid.get());
  const auto q = toJoints(space, mid.get());
  EXPECT_NEAR(std::abs(q[0]), M_PI, 1e-12);  // through pi, not through 0
  EXPECT_NEAR(q[1], 0.0, 1e-12);
}

TEST_F(StateSpaceTest, RejectsSpacesThatAreNotJointSpaces) {
  EXPECT_THROW(requireJointSpace(ob::RealVectorStateSpace(2)), std::invalid_argument);
  auto compound = std::make_shared<ob::CompoundStateSpace>();
  compound->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
  compound->addSubspace(std::make_shared<ob::SE2StateSpace>(), 1.0);
  try {
    requireJointSpace(*compound);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("subspace 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(requireJointSpace(ob::CompoundStateSpace()), std::invalid_argument);
  // A joint space made by hand is fine.
  auto by_hand = std::make_shared<ob::CompoundStateSpace>();
  by_hand->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
  by_hand->addSubspace(std::make_shared<ob::RealVectorStateSpace>(1), 1.0);
  EXPECT_NO_THROW(requireJointSpace(*by_hand));
}

TEST_F(StateSpaceTest, SpaceInformationCarriesOurCheckers) {
  const auto si = makeSpaceInformation(defaultScene(), 4, 64);
  EXPECT_TRUE(si->isSetup());
  EXPECT_NE(dynamic_cast<const MujocoStateValidityChecker*>(si->getStateValidityChecker().get()),
            nullptr);
  const auto* validator =
      dynamic_cast<const MujocoMotionValidator*>(si->getMotionValidator().get());
  ASSERT_NE(validator, nullptr);
  EXPECT_DOUBLE_EQ(validator->getMaxStep(), 2 * M_PI / 64 / 4);
  EXPECT_THROW(makeSpaceInformation(defaultScene(), 0), std::invalid_argument);
  EXPECT_THROW(makeSpaceInformation(nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace mpm::bridge
