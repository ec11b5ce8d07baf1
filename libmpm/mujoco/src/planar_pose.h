#pragma once
// The planar checker's per-query state (internal to the MuJoCo layer): the poses of the
// moving bodies and geoms at the last query (planar_poses.cpp computes them), the caches
// and the memos.

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "geometry_3d.h"
#include "planar_model.h"

namespace mpm::mujoco {

// All the per-query state: poses of the moving bodies and geoms (the samples of a lattice
// move turn one joint: the bodies before it keep their poses, and their sines and cosines).
struct PlanarArmChecker::Pose {
  using Vec3 = geometry::Vec3;
  struct Frame {
    Vec3 origin;
    double angle = 0.0, cos = 1.0, sin = 0.0;
    bool moved = false;   // by the last computeFrames()
    bool stale = true;    // not computed from the values in joint_q: skipped since
    bool placed = false;  // its geoms since it moved
  };
  std::vector<Frame> frames;    // per body
  std::vector<double> joint_q;  // per arm joint, the value the frames were computed from
  // Per geom (fixed ones keep theirs): its centre, z axis and a box around it; and its
  // outline from above, if asked for since it moved.
  struct Placed {
    Vec3 center, axis;
    geometry::PlanarBounds bounds;
    bool outline_stale = true;
    geometry::Rectangle outline;
  };
  std::vector<Placed> geoms;
  // std::cos and std::sin of angles seen before, direct-mapped by the angle's bits: lattice
  // queries come back to the same angles, bit for bit.
  struct Trig {
    std::uint64_t bits;
    double cos, sin;
  };
  std::vector<Trig> trig;
  const Trig& trigOf(double radians) {
    const std::uint64_t bits = planar::bitsOf(radians);
    Trig& t = trig[(bits * planar::kHashMultiplier) >> (64 - planar::kTrigBits)];
    if (t.bits != bits) t = {bits, std::cos(radians), std::sin(radians)};
    return t;
  }
  // Per memoised group, direct-mapped entries of a verdict (kNoVerdict if none) and the
  // bits of the joint value it is for, one after the other.
  static constexpr std::uint64_t kNoVerdict = ~std::uint64_t{0};
  std::vector<std::vector<std::uint64_t>> memo;
  std::vector<double> last_q;  // jointClearance() memo
  double last_horizon = -1.0;
  std::vector<double> last_radians;
  // jointClearance(): per pair, the squared distance between the geoms' centres beyond
  // which the pair lets every joint turn past `far_horizon`.
  std::vector<double> far2;
  double far_horizon = std::numeric_limits<double>::quiet_NaN();
  // jointClearance()'s last computed query (none if anchor_q is empty, or if some pair was
  // not clear there), which bounds later ones nearby: per pair, its distance less the band,
  // or for a pair found far apart by its bounding spheres the squared distance of the
  // centres (anchor_far).
  std::vector<double> anchor_q;
  double anchor_horizon = -1.0;
  std::vector<double> anchor_d;
  std::vector<char> anchor_far;
  std::size_t anchor_failed = 0;  // the pair that last kept the anchor from certifying
};

}  // namespace mpm::mujoco
