#include "mpm/lattice/lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace mpm {
namespace {

// The shipped arms: a wrapping base joint and joints limited to +-180 degrees, given in
// degrees and converted to radians (so pi is not hit exactly).
std::vector<JointRange> arm(int n) {
  std::vector<JointRange> joints{{"joint1", true, 0, 0}};
  const double deg = M_PI / 180.0;
  for (int i = 1; i < n; ++i)
    joints.push_back({"joint" + std::to_string(i + 1), false, -180 * deg, 180 * deg});
  return joints;
}

TEST(Lattice, RejectsBadUnits) {
  EXPECT_THROW(Lattice(2, arm(2)), std::invalid_argument);
  EXPECT_THROW(Lattice(7, arm(2)), std::invalid_argument);
  EXPECT_THROW(Lattice(-8, arm(2)), std::invalid_argument);
  EXPECT_NO_THROW(Lattice(4, arm(2)));
  try {
    Lattice(255, arm(2));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("255"), std::string::npos) << e.what();
  }
}

TEST(Lattice, RangesBecomeIndexBounds) {
  Lattice lattice(256, arm(3));
  EXPECT_DOUBLE_EQ(lattice.delta(), M_PI / 128);
  EXPECT_EQ(lattice.minIndex(0), -128);  // wrapping: [-units/2, units/2)
  EXPECT_EQ(lattice.maxIndex(0), 127);
  EXPECT_EQ(lattice.minIndex(1), -128);  // +-180 deg admits both ends
  EXPECT_EQ(lattice.maxIndex(1), 128);
  Lattice narrow(16, {{"a", false, -0.5, 1.0}});  // delta = 0.3927
  EXPECT_EQ(narrow.minIndex(0), -1);
  EXPECT_EQ(narrow.maxIndex(0), 2);
  EXPECT_THROW(Lattice(16, {{"a", false, 0.1, 0.2}}), std::invalid_argument);  // no value
  EXPECT_THROW(Lattice(16, {{"a", false, 0.0, std::nan("")}}), std::invalid_argument);
  // Found by fuzz/scene_fuzzer.cpp: a finite range whose indices no int holds (converting
  // them was undefined behaviour).
  EXPECT_THROW(Lattice(256, {{"a", false, -1e300, 1e300}}), std::invalid_argument);
  EXPECT_THROW(Lattice(256, {{"a", false, 0.0, 1e10}}), std::invalid_argument);
}

TEST(Lattice, ActionsWrapOnlyOnWrappingJoints) {
  Lattice lattice(8, arm(2));  // joint 0 in [-4, 3], joint 1 in [-4, 4]
  int c[2] = {3, 4};
  EXPECT_TRUE(lattice.applyAction(c, 0));  // +1 on joint 0 wraps 3 -> -4
  EXPECT_EQ(c[0], -4);
  EXPECT_TRUE(lattice.applyAction(c, 1));  // -1 on joint 0 wraps back
  EXPECT_EQ(c[0], 3);
  EXPECT_FALSE(lattice.applyAction(c, 2));  // +1 on joint 1 leaves the range
  EXPECT_EQ(c[1], 4);
  EXPECT_TRUE(lattice.applyAction(c, 3));
  EXPECT_EQ(c[1], 3);
  EXPECT_EQ(lattice.numActions(), 4);
  EXPECT_EQ(lattice.noAction(), 4);
}

TEST(Lattice, KeysRoundTrip) {
  Lattice lattice(256, arm(4));
  std::mt19937 rng(7);
  for (int trial = 0; trial < 1000; ++trial) {
    LatticeConfig c(4);
    for (int i = 0; i < 4; ++i) {
      std::uniform_int_distribution<int> d(lattice.minIndex(i), lattice.maxIndex(i));
      c[i] = d(rng);
    }
    const int prev = static_cast<int>(rng() % 9);
    const StateKey key = lattice.encode(c, prev);
    EXPECT_EQ(lattice.decode(key), c);
    EXPECT_EQ(lattice.previousAction(key), prev);
    EXPECT_EQ(lattice.configurationKey(key), lattice.encode(c, 0));
  }
}

// Up to 2^28 configurations a key is the joints' values one after another; above, the
// lowest 2 dof bits are the two low bits of every value, so that a block of 4 values per
// joint (a 4-link lattice's 256, one page of the state tables' direct index) shares the
// rest of the key. Either way the keys round-trip and stay below keyBound().
TEST(Lattice, LargeLatticesKeepBlocksOfNeighboursTogether) {
  const Lattice small(256, arm(3));  // 8 + 9 + 9 bits
  EXPECT_FALSE(small.blocked());
  EXPECT_EQ(small.encode({-128, -128, -128}, 0), 0u);
  EXPECT_EQ(small.encode({-127, -128, -128}, 0), 1u);
  EXPECT_EQ(small.encode({-128, -127, -128}, 0), StateKey{1} << 8);
  EXPECT_EQ(small.encode({-128, -128, -127}, 0), StateKey{1} << 17);

  const Lattice large(256, arm(4));  // 8 + 9 + 9 + 9 bits
  ASSERT_TRUE(large.blocked());
  EXPECT_EQ(large.keyBound(false), std::uint64_t{1} << 35);
  EXPECT_EQ(large.encode({-128, -128, -128, -128}, 0), 0u);
  EXPECT_EQ(large.encode({-127, -128, -128, -128}, 0), 1u);
  EXPECT_EQ(large.encode({-128, -127, -128, -128}, 0), 4u);
  EXPECT_EQ(large.encode({-128, -128, -128, -127}, 0), 64u);
  EXPECT_EQ(large.encode({-124, -128, -128, -128}, 0), 256u);      // the next block of joint 0
  EXPECT_EQ(large.encode({-128, -124, -128, -128}, 0), 64u << 8);  // ... of joint 1
  EXPECT_EQ(large.encode({127, 128, 128, 128}, 0),
            (3u | 0u << 2 | 0u << 4 | 0u << 6) |
                (StateKey{63} | StateKey{64} << 6 | StateKey{64} << 13 | StateKey{64} << 20) << 8);
  // Every configuration of one block: one key prefix, 256 distinct low bytes.
  std::vector<bool> seen(256, false);
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      for (int c = 0; c < 4; ++c)
        for (int d = 0; d < 4; ++d) {
          const StateKey key = large.encode({8 + a, -20 + b, 4 + c, 100 + d}, 0);
          EXPECT_EQ(key >> 8, large.encode({8, -20, 4, 100}, 0) >> 8);
          EXPECT_FALSE(seen[key & 255]);
          seen[key & 255] = true;
        }

  // Joints of 1, 2, 3 and 257 values (0, 1, 2 and 9 bits) and a wrapping one, with actions.
  const double deg = M_PI / 180.0;
  const Lattice odd(256, {{"one", false, 0.0, 0.0},
                          {"two", false, 0.0, 1.5 * deg},
                          {"three", false, -1.5 * deg, 1.5 * deg},
                          {"wide", false, -180 * deg, 180 * deg},
                          {"turn", true, 0, 0},
                          {"wide2", false, -180 * deg, 180 * deg},
                          {"wide3", false, -180 * deg, 180 * deg}});
  ASSERT_TRUE(odd.blocked());
  ASSERT_EQ(odd.maxIndex(0) - odd.minIndex(0), 0);
  ASSERT_EQ(odd.maxIndex(1) - odd.minIndex(1), 1);
  ASSERT_EQ(odd.maxIndex(2) - odd.minIndex(2), 2);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 2000; ++trial) {
    LatticeConfig c(odd.dof());
    for (std::size_t i = 0; i < odd.dof(); ++i) {
      std::uniform_int_distribution<int> d(odd.minIndex(i), odd.maxIndex(i));
      c[i] = d(rng);
    }
    const int prev = static_cast<int>(rng() % (odd.numActions() + 1));
    const StateKey key = odd.encode(c, prev);
    ASSERT_EQ(odd.decode(key), c);
    ASSERT_EQ(odd.previousAction(key), prev);
    ASSERT_LT(odd.configurationKey(key), odd.keyBound(false));
    ASSERT_LT(key, odd.keyBound(true));
  }
}

// Up to 7 wrapping joints at 256 units pack into a key (9 bits each and the action); more,
// up to kMaxJoints, are interned; more than that are refused with the count.
TEST(Lattice, PacksWhatFits64BitsAndRefusesMoreThan32Joints) {
  const JointRange wrap{"", true, 0, 0};
  EXPECT_TRUE(Lattice(256, std::vector<JointRange>(6, wrap)).packs());
  EXPECT_FALSE(Lattice(1 << 12, std::vector<JointRange>(7, wrap)).packs());
  EXPECT_FALSE(Lattice(256, std::vector<JointRange>(8, wrap)).packs());
  EXPECT_FALSE(Lattice(256, std::vector<JointRange>(32, wrap)).packs());
  EXPECT_TRUE(Lattice(4, std::vector<JointRange>(25, wrap)).packs());  // 2 bits a joint
  try {
    Lattice(256, std::vector<JointRange>(33, wrap));
    FAIL() << "33 joints accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at most 32 joints, the arm has 33"), std::string::npos)
        << e.what();
  }
}

TEST(Lattice, NearestSnapsAndNormalises) {
  Lattice lattice(256, arm(2));
  double snap = 0.0;
  EXPECT_EQ(lattice.nearestIndex(0, 2 * M_PI + 0.0001, &snap), 0);
  EXPECT_NEAR(snap, 0.0001, 1e-12);
  EXPECT_EQ(lattice.nearestIndex(0, M_PI), -128);  // pi is the wrapping joint's -pi
  EXPECT_EQ(lattice.nearestIndex(0, -M_PI / 2), -64);
  EXPECT_EQ(lattice.nearestIndex(1, M_PI), 128);
  EXPECT_THROW(lattice.nearestIndex(1, 3.2), std::invalid_argument);
  EXPECT_THROW(lattice.nearestIndex(0, std::nan("")), std::invalid_argument);
  EXPECT_THROW(lattice.nearestIndex(0, std::numeric_limits<double>::infinity()),
               std::invalid_argument);
  EXPECT_THROW(lattice.nearest({0.0}), std::invalid_argument);  // wrong joint count
}

// An angle's index may leave every integer type; a wrapping joint reduces the angle first,
// a limited one rejects it before rounding.
TEST(Lattice, HugeAnglesWrapOrAreRejected) {
  Lattice lattice(256, arm(2));
  const double delta = 2.0 * M_PI / 256;
  auto expected = [delta](double radians) {  // the nearest index in [-128, 128)
    const long k = std::lround(std::remainder(radians, 2.0 * M_PI) / delta);
    return static_cast<int>(k >= 128 ? k - 256 : k);
  };
  for (double turns : {1e6, 1e12, 1e18}) {
    const double radians = 2.0 * M_PI * turns + 5.2 * delta;
    double snap = 0.0;
    EXPECT_EQ(lattice.nearestIndex(0, radians, &snap), expected(radians)) << turns;
    EXPECT_LE(snap, delta / 2 + 1e-12) << turns;
  }
  double snap = -1.0;
  const int index = lattice.nearestIndex(0, 1e300, &snap);
  EXPECT_EQ(index, expected(1e300));
  EXPECT_LE(snap, delta / 2 + 1e-12);
  EXPECT_THROW(lattice.nearestIndex(1, 1e300), std::invalid_argument);
  EXPECT_THROW(lattice.nearestIndex(1, -1e300), std::invalid_argument);
}

TEST(Lattice, DistanceGoesTheShortWayOnWrappingJointsOnly) {
  Lattice lattice(256, arm(2));
  EXPECT_EQ(lattice.distance(0, -120, 120), 16);
  EXPECT_EQ(lattice.distance(1, -120, 120), 240);
  EXPECT_EQ(lattice.distance({-120, -120}, {120, 120}), 256);
}

}  // namespace
}  // namespace mpm
