#pragma once
// The planar checker's model (internal to the MuJoCo layer): everything read once from the
// MuJoCo model (planar_model.cpp builds it), and the small helpers its files share. See
// planar_arm_checker.h for what it decides and how.

#include <mujoco/mujoco.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "geometry_3d.h"
#include "mpm/mujoco/planar_arm_checker.h"
#include "primitive_contacts.h"

namespace mpm::mujoco {
namespace planar {

using geometry::Vec3;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Sizes of the direct-mapped caches, as powers of two: the sines and cosines (shared by
// all bodies), and the memo of a group keyed by one joint (64 KiB): a lattice of 256 units
// with 8 checks a step has 2048 values per joint.
constexpr int kTrigBits = 12;
constexpr int kMemoBits = 12;
constexpr std::uint64_t kHashMultiplier = 0x9E3779B97F4A7C15ull;  // 2^64 / golden ratio

inline Vec3 vec(const double* p) { return {p[0], p[1], p[2]}; }

inline std::uint64_t bitsOf(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
}

// The plane frame: the world turned so that the hinges' common axis is z, where every
// moving frame turns about z and the planar machinery (turns about z, boxes in the xy
// plane, heights along z) applies. For arms whose hinges turn about world z it is the
// world itself, bit for bit.
struct PlaneFrame {
  double rot[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major: plane = rot world
  bool identity = true;
  Vec3 toPlane(Vec3 v) const {
    if (identity) return v;
    return {rot[0] * v.x + rot[1] * v.y + rot[2] * v.z, rot[3] * v.x + rot[4] * v.y + rot[5] * v.z,
            rot[6] * v.x + rot[7] * v.y + rot[8] * v.z};
  }
  Vec3 toWorld(Vec3 v) const { return identity ? v : geometry::toFrame(rot, v); }
};

// Rotation about z by the angle with cosine c and sine s.
inline Vec3 rotate(double c, double s, Vec3 v) {
  return {c * v.x - s * v.y, s * v.x + c * v.y, v.z};
}

}  // namespace planar

// Everything read from the model once.
struct PlanarArmChecker::Model {
  using Tolerance = contact::Tolerance;
  using Vec3 = geometry::Vec3;
  struct Joint {
    int q;        // index into the configuration
    Vec3 pos;     // anchor in its body's frame
    double sign;  // the axis is +n or -n (z or -z in the plane frame)
    double q0;    // MuJoCo turns by qpos - qpos0
  };
  // A body whose pose depends on the configuration, in MuJoCo's (parents first) order. Its
  // frame is one that turns about z in the plane frame: MuJoCo's body frame where that
  // turns about n only at qpos0; else MuJoCo's orientation at qpos0 is folded into the
  // poses of what the body carries (its joints' anchors, geoms, child bodies, the site),
  // and its frame starts as its parent's. "Its frame" below is that one.
  struct Body {
    int parent;    // index into bodies, or -1 for a fixed parent
    Vec3 offset;   // fixed parent: origin (plane frame) before the joints; else in its parent's
    double angle;  // fixed parent: angle (plane frame) before the joints; else in its parent's
    int joint_begin, joint_end;
    std::uint32_t chain = 0;  // bit j: joint j moves it
    bool offset_joints;       // some joint's anchor is not the body origin
    std::vector<int> geoms;   // indices into geoms of the pairs' geoms on this body
    std::size_t place_begin = 0, place_end = 0;  // their placements
  };
  // What placing a moving geom needs, compact: its pose in its body's frame, and the axis
  // segment within whose radius it lies (a sphere, capsule or cylinder), for its box
  // (geometry::segmentBounds()).
  struct Placement {
    int geom;
    Vec3 local_pos, local_axis;
    double half, radius;
  };
  enum class Kind : std::uint8_t {  // cheapest test first
    kSphereSphere,
    kSphereCapsule,
    kSphereCylinder,
    kPlaneSphere,
    kPlaneCapsule,
    kPlaneCylinder,
    kCapsuleCapsule,
    kCylinderCylinder,
    kSphereBox,
    kCylinderBox,
    kCapsuleBox
  };
  struct Geom {
    int id;           // MuJoCo's
    int type;         // mjtGeom
    int body;         // index into bodies, or -1: fixed
    Vec3 local_pos;   // moving geoms: pose in the body frame
    Vec3 local_axis;  // ... the geom's z axis
    Vec3 pos;         // pose in the plane frame (at qpos0, of moving geoms)
    double mat[9];
    double size[3];
    double rbound;
    std::uint32_t joints = 0;  // bit j: joint j moves it
    int root_joint = -1;       // the first joint on its chain (its axis never moves)
    int up = 2;                // a box with an axis along z: which one (its height is along it)
  };
  struct Pair {
    int a = -1, b = -1;  // MuJoCo's order: type(a) <= type(b)
    Kind kind = Kind::kSphereSphere;
    bool sorted = false;         // MuJoCo pairs it in its single-precision broadphase only
    Tolerance tol;               // its band
    double sure_gap = 0.0;       // contact::sureGap(tol)
    bool sphere_filter = false;  // MuJoCo's bounding-sphere filter applies
    bool plane_filter = false;   // ... its plane filter
    double rbound_sum = 0.0;     // of the two geoms
    double filter_in2 = 0.0;     // squared (rbound sum -+ band)
    double filter_out2 = 0.0;
    std::uint32_t joints = 0;       // joints that move one geom relative to the other
    std::vector<double> inv_reach;  // per joint: 1 / distance bound from its axis, or 0
    std::vector<double> reach;      // per joint: that distance bound, or 0
    double min_inv_reach = 0.0;     // min over those joints of inv_reach
    double max_reach = 0.0;         // 1 / min_inv_reach
  };
  // Pairs [begin, end) of one moving geom (a's if both move; or b, if neither moves) with
  // fixed geoms, or with moving ones.
  struct Run {
    int moving = -1;
    bool fixed = true;  // the other geoms are fixed
    std::size_t begin = 0, end = 0;
  };
  // Pairs whose answers depend on the same joints (those that move either geom). If that
  // is one joint and the arm has more, the group's verdict is memoised by its value: the
  // first link's obstacles, asked about again whenever a later joint turns. (Groups of more
  // joints would hit less, a search visiting a small part of their combinations, from
  // tables beyond the caches: on the paper's 3- and 4-link tasks, memoising them saved
  // 10-20 % of the instructions and cost more than that in time.)
  struct Group {
    std::uint32_t joints = 0;
    int key = -1;  // memoised: the index into the configuration of its joint
    std::vector<Run> runs;
  };

  std::vector<Joint> joints;
  std::vector<Body> bodies;
  std::vector<Placement> placements;
  std::vector<int> body_index;  // MuJoCo body id -> index into bodies, or -1
  std::vector<Geom> geoms;
  std::vector<Pair> pairs;
  // Per pair with a fixed geom: that geom's box grown by the pair's sure gap.
  std::vector<geometry::PlanarBounds> grown;
  std::vector<Group> groups;  // fewest joints first
  std::vector<double> sweep;  // per joint
  int site_body = -1;
  Vec3 site_pos;
  planar::PlaneFrame plane;  // the world turned to take the hinges' axis to z
  Tolerance tol;

  // Builds the model, using `d` (the scene's data, any state); false (and why) if the
  // scene does not fit.
  bool build(const Scene& scene, mjData* d, std::string* why);
  // CollisionChecker's answer for one pair at a pose (MuJoCo's; for a capsule and a box,
  // the geometry's), as far as rounding lets us tell.
  contact::Verdict test(Pose& pose, const Pair& pair) const;
  // An xy box holding the geom with centre c and z axis `axis`.
  static geometry::PlanarBounds boundsAt(const Geom& g, Vec3 c, Vec3 axis);
  // The outline from above of geom g (a cylinder with a horizontal axis, or a box rotated
  // about z) at the pose: computed when first asked for, as few pairs need it.
  const geometry::Rectangle& outline(Pose& pose, int g) const;
  // The distance between the pair's geometries (negative in penetration, only as a sign),
  // exact up to rounding; or any lower bound on it that is >= `enough`, if one is cheaper.
  double distance(Pose& pose, const Pair& pair,
                  double enough = std::numeric_limits<double>::infinity()) const;

 private:
  bool fail(std::string* why, const std::string& reason) {
    if (why) *why = reason;
    return false;
  }
  double reach(const mjModel* m, const Geom& geom, int joint) const;
};

}  // namespace mpm::mujoco
