#include "mpm/mujoco/planar_arm_checker.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

#include "collision_pairs.h"
#include "geometry_3d.h"
#include "primitive_contacts.h"

namespace mpm::mujoco {
namespace {

using contact::Tolerance;
using geometry::dot;
using geometry::norm;
using geometry::norm2;
using geometry::Vec3;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// How far from exact a frame may be and still count as rotated about z only: its effect on
// positions stays far below the band.
constexpr double kPlanarTolerance = 1e-12;
// The band, relative to the model's extent: answers this near a contact are left to
// MuJoCo. Our positions differ from MuJoCo's by ~1e-15 of the extent. Pairs MuJoCo's
// broadphase finds by sorting bounding boxes in single precision (relative error 6e-8) may
// be skipped by it when they penetrate by less than about 1e-7 of the extent.
constexpr double kBand = 1e-11;
constexpr double kSortedBand = 1e-6;

// Sizes of the direct-mapped caches, as powers of two: the sines and cosines (shared by
// all bodies), and the memo of a group keyed by one joint (64 KiB): a lattice of 256 units
// with 8 checks a step has 2048 values per joint.
constexpr int kTrigBits = 12;
constexpr int kMemoBits = 12;
constexpr std::uint64_t kHashMultiplier = 0x9E3779B97F4A7C15ull;  // 2^64 / golden ratio

Vec3 vec(const double* p) { return {p[0], p[1], p[2]}; }

std::uint64_t bitsOf(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
}

// The first of the boxes [k, end), sorted by their left sides, that `box` meets (end if
// none): apart(box, boxes[k], 0), with a stop where the rest start right of it.
std::size_t firstMeeting(const geometry::PlanarBounds& box, const geometry::PlanarBounds* boxes,
                         std::size_t k, std::size_t end) {
  for (; k < end; ++k) {
    const geometry::PlanarBounds& b = boxes[k];
    if (b.x0 > box.x1) return end;
    if (!(box.x0 > b.x1 || box.y0 > b.y1 || b.y0 > box.y1)) return k;
  }
  return end;
}

int bitCount(std::uint32_t x) {
  int n = 0;
  for (; x; x &= x - 1) ++n;
  return n;
}

// Rotation about z by the angle with cosine c and sine s.
Vec3 rotate(double c, double s, Vec3 v) { return {c * v.x - s * v.y, s * v.x + c * v.y, v.z}; }

double planarNorm(const double* p) { return std::hypot(p[0], p[1]); }

// Whether the frame is rotated about z only (or, if `flipped_ok`, also turned upside down).
bool isZRotation(const double* mat, bool flipped_ok = false) {
  return std::abs(mat[2]) <= kPlanarTolerance && std::abs(mat[5]) <= kPlanarTolerance &&
         std::abs(mat[6]) <= kPlanarTolerance && std::abs(mat[7]) <= kPlanarTolerance &&
         (flipped_ok ? std::abs(mat[8]) : mat[8]) >= 1.0 - kPlanarTolerance;
}

// The radius of the largest ball inside a geom of a type MuJoCo collides through libccd.
double inradius(int type, const double* size) {
  switch (type) {
    case mjGEOM_SPHERE:
    case mjGEOM_CAPSULE:
      return size[0];
    case mjGEOM_CYLINDER:
      return std::min(size[0], size[1]);
    case mjGEOM_BOX:
      return std::min({size[0], size[1], size[2]});
    default:
      return 0.0;
  }
}

const char* typeName(int type) {
  switch (type) {
    case mjGEOM_PLANE:
      return "plane";
    case mjGEOM_HFIELD:
      return "height field";
    case mjGEOM_SPHERE:
      return "sphere";
    case mjGEOM_CAPSULE:
      return "capsule";
    case mjGEOM_ELLIPSOID:
      return "ellipsoid";
    case mjGEOM_CYLINDER:
      return "cylinder";
    case mjGEOM_BOX:
      return "box";
    case mjGEOM_MESH:
      return "mesh";
    default:
      return "unknown";
  }
}

std::string objectName(const mjModel* m, mjtObj type, int id, const char* kind) {
  const char* n = mj_id2name(m, type, id);
  return n ? std::string(n) : std::string(kind) + " " + std::to_string(id);
}

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

}  // namespace

// Everything read from the model once.
struct PlanarArmChecker::Model {
  struct Joint {
    int q;        // index into the configuration
    Vec3 pos;     // anchor in its body's frame
    double sign;  // the axis is +z or -z
    double q0;    // MuJoCo turns by qpos - qpos0
  };
  // A body whose pose depends on the configuration, in MuJoCo's (parents first) order.
  struct Body {
    int parent;    // index into bodies, or -1 for a fixed parent
    Vec3 offset;   // fixed parent: origin in world before the joints; else body_pos
    double angle;  // fixed parent: world angle before the joints; else angle of body_quat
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
    Vec3 pos;         // fixed geoms: world pose
    double mat[9];
    double size[3];
    double rbound;
    std::uint32_t joints = 0;  // bit j: joint j moves it
    int root_joint = -1;       // the first joint on its chain (its axis never moves)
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
  double reach(const mjModel* m, int geom_id, int joint) const;
};

// All the per-query state: poses of the moving bodies and geoms (the samples of a lattice
// move turn one joint: the bodies before it keep their poses, and their sines and cosines).
struct PlanarArmChecker::Pose {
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
    const std::uint64_t bits = bitsOf(radians);
    Trig& t = trig[(bits * kHashMultiplier) >> (64 - kTrigBits)];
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

// An upper bound on the planar distance between joint `joint`'s axis and any point of
// geom `geom_id`, over all configurations: lengths along the chain (rotations about z keep
// planar lengths) plus the geom's bounding radius.
double PlanarArmChecker::Model::reach(const mjModel* m, int geom_id, int joint) const {
  const int jid = joint;  // arm joint j is MuJoCo joint j (Scene: every joint is an arm joint)
  const int joint_body = m->jnt_bodyid[jid];
  double sum = planarNorm(m->jnt_pos + 3 * jid);
  for (int k = jid + 1; k < m->body_jntadr[joint_body] + m->body_jntnum[joint_body]; ++k) {
    sum += 2.0 * planarNorm(m->jnt_pos + 3 * k);
  }
  for (int b = m->geom_bodyid[geom_id]; b != joint_body; b = m->body_parentid[b]) {
    sum += planarNorm(m->body_pos + 3 * b);
    for (int k = m->body_jntadr[b]; k < m->body_jntadr[b] + m->body_jntnum[b]; ++k) {
      sum += 2.0 * planarNorm(m->jnt_pos + 3 * k);
    }
  }
  return sum + planarNorm(m->geom_pos + 3 * geom_id) + m->geom_rbound[geom_id];
}

bool PlanarArmChecker::Model::build(const Scene& scene, mjData* d, std::string* why) {
  const mjModel* m = &scene.model();
  if (mjcb_contactfilter) return fail(why, "a user contact filter (mjcb_contactfilter) is set");

  // The model at qpos0: poses of everything that does not move, and of the frames before
  // the joints turn.
  mj_resetData(m, d);
  mj_kinematics(m, d);

  const auto& arm = scene.joints();
  if (arm.size() > 32) return fail(why, "more than 32 joints");
  for (std::size_t i = 0; i < arm.size(); ++i) {
    if (arm[i].joint_id != static_cast<int>(i)) {
      return fail(why, "the arm's joints are not MuJoCo's joints in order");
    }
  }
  // Moving bodies: those with a joint on the way to the world body.
  body_index.assign(m->nbody, -1);
  for (int b = 1; b < m->nbody; ++b) {
    const int parent = m->body_parentid[b];
    const bool moving = m->body_jntnum[b] > 0 || body_index[parent] >= 0;
    if (!moving) continue;
    const std::string bname = objectName(m, mjOBJ_BODY, b, "body");
    if (!isZRotation(d->xmat + 9 * b)) {
      return fail(why, "body '" + bname + "' is not rotated about the world z axis only");
    }
    Body body;
    body.parent = body_index[parent];
    if (body.parent < 0) {
      double rotated[3];
      mju_rotVecMat(rotated, m->body_pos + 3 * b, d->xmat + 9 * parent);
      body.offset = vec(d->xpos + 3 * parent) + vec(rotated);
      body.angle = std::atan2(d->xmat[9 * b + 3], d->xmat[9 * b + 0]);
    } else {
      const double* quat = m->body_quat + 4 * b;
      if (std::abs(quat[1]) > kPlanarTolerance || std::abs(quat[2]) > kPlanarTolerance) {
        return fail(why, "body '" + bname + "' is not rotated about z only in its parent");
      }
      body.offset = vec(m->body_pos + 3 * b);
      body.angle = 2.0 * std::atan2(quat[3], quat[0]);
    }
    body.joint_begin = static_cast<int>(joints.size());
    body.offset_joints = false;
    for (int j = m->body_jntadr[b]; j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      const double* axis = m->jnt_axis + 3 * j;
      const std::string jname = objectName(m, mjOBJ_JOINT, j, "joint");
      if (m->jnt_type[j] != mjJNT_HINGE) return fail(why, "joint '" + jname + "' is no hinge");
      if (std::abs(axis[0]) > kPlanarTolerance || std::abs(axis[1]) > kPlanarTolerance) {
        return fail(why, "joint '" + jname + "' turns about an axis that is not world z");
      }
      const Vec3 pos = vec(m->jnt_pos + 3 * j);
      body.offset_joints = body.offset_joints || pos.x != 0.0 || pos.y != 0.0;
      joints.push_back({j, pos, axis[2] > 0 ? 1.0 : -1.0, m->qpos0[m->jnt_qposadr[j]]});
    }
    body.joint_end = static_cast<int>(joints.size());
    body.chain = body.parent >= 0 ? bodies[body.parent].chain : 0;
    for (int j = m->body_jntadr[b]; j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      body.chain |= std::uint32_t{1} << j;
    }
    body_index[b] = static_cast<int>(bodies.size());
    bodies.push_back(body);
  }

  site_body = body_index[m->site_bodyid[scene.siteId()]];
  site_pos = vec(m->site_pos + 3 * scene.siteId());
  if (site_body < 0) return fail(why, "the end-effector site does not move with the arm");

  // Every geom pair mj_collision could test, in MuJoCo's order within a pair.
  const std::vector<GeomPair> candidates = collisionPairs(m);

  // The geoms of those pairs, and what each pair is.
  std::vector<int> geom_index(m->ngeom, -1);
  auto geomOf = [&](int g) {
    if (geom_index[g] >= 0) return geom_index[g];
    Geom geom;
    geom.id = g;
    geom.type = m->geom_type[g];
    geom.body = body_index[m->geom_bodyid[g]];
    std::copy(m->geom_size + 3 * g, m->geom_size + 3 * g + 3, geom.size);
    geom.rbound = m->geom_rbound[g];
    geom.pos = vec(d->geom_xpos + 3 * g);
    std::copy(d->geom_xmat + 9 * g, d->geom_xmat + 9 * g + 9, geom.mat);
    double local[9];
    mju_quat2Mat(local, m->geom_quat + 4 * g);
    geom.local_pos = vec(m->geom_pos + 3 * g);
    geom.local_axis = {local[2], local[5], local[8]};
    for (int b = m->geom_bodyid[g]; b > 0; b = m->body_parentid[b]) {
      for (int j = m->body_jntadr[b]; j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
        geom.joints |= std::uint32_t{1} << j;
        geom.root_joint = j;  // the last one found is nearest the world
      }
    }
    if (geom.body >= 0) {
      // The first joint of the chain: walking up stops at the first body's last joint.
      const int root_body = m->jnt_bodyid[geom.root_joint];
      geom.root_joint = m->body_jntadr[root_body];
    }
    geom_index[g] = static_cast<int>(geoms.size());
    if (geom.body >= 0) bodies[geom.body].geoms.push_back(geom_index[g]);
    geoms.push_back(geom);
    return geom_index[g];
  };
  // A cylinder's axis stays horizontal if it is at qpos0: moving frames turn about z.
  auto horizontal = [&](int g) { return std::abs(d->geom_xmat[9 * g + 8]) <= kPlanarTolerance; };
  auto describe = [&](int g) {
    return "geom '" + objectName(m, mjOBJ_GEOM, g, "geom") + "' (" + typeName(m->geom_type[g]) +
           (body_index[m->geom_bodyid[g]] >= 0 ? ", moving" : ", fixed") + ")";
  };

  for (const GeomPair& c : candidates) {
    const int g1 = c.g1, g2 = c.g2;
    const int t1 = m->geom_type[g1], t2 = m->geom_type[g2];
    const bool moving1 = body_index[m->geom_bodyid[g1]] >= 0;
    const bool moving2 = body_index[m->geom_bodyid[g2]] >= 0;
    const std::string what = describe(g1) + " and " + describe(g2);
    if (c.any_margin) {
      return fail(why, what + " may collide with a nonzero margin; only margin 0 is supported");
    }
    Kind kind;
    if (t1 == mjGEOM_SPHERE && t2 == mjGEOM_SPHERE) {
      kind = Kind::kSphereSphere;
    } else if (t1 == mjGEOM_SPHERE && t2 == mjGEOM_CAPSULE) {
      kind = Kind::kSphereCapsule;
    } else if (t1 == mjGEOM_CAPSULE && t2 == mjGEOM_CAPSULE) {
      kind = Kind::kCapsuleCapsule;
    } else if (t1 == mjGEOM_SPHERE && t2 == mjGEOM_BOX && !moving2) {
      kind = Kind::kSphereBox;
    } else if (t1 == mjGEOM_CAPSULE && t2 == mjGEOM_BOX && !moving2) {
      kind = Kind::kCapsuleBox;
    } else if (t1 == mjGEOM_PLANE && t2 == mjGEOM_SPHERE && !moving1) {
      kind = Kind::kPlaneSphere;
    } else if (t1 == mjGEOM_PLANE && t2 == mjGEOM_CAPSULE && !moving1) {
      kind = Kind::kPlaneCapsule;
    } else if (t1 == mjGEOM_SPHERE && t2 == mjGEOM_CYLINDER) {
      kind = Kind::kSphereCylinder;
    } else if (t1 == mjGEOM_PLANE && t2 == mjGEOM_CYLINDER && !moving1) {
      kind = Kind::kPlaneCylinder;
    } else if (t1 == mjGEOM_CYLINDER && t2 == mjGEOM_CYLINDER && horizontal(g1) && horizontal(g2) &&
               std::abs(d->geom_xpos[3 * g1 + 2] - d->geom_xpos[3 * g2 + 2]) <= kPlanarTolerance) {
      kind = Kind::kCylinderCylinder;
    } else if (t1 == mjGEOM_CYLINDER && t2 == mjGEOM_BOX && !moving2 && horizontal(g1) &&
               isZRotation(d->geom_xmat + 9 * g2, true)) {
      kind = Kind::kCylinderBox;  // the box's height is checked below, with the band
    } else if (t1 == mjGEOM_CYLINDER || t2 == mjGEOM_CYLINDER) {
      return fail(why, what +
                           " may collide: MuJoCo tests that pair with its general convex "
                           "solver (libccd), which the planar checker replaces only for "
                           "cylinders against spheres, planes, boxes rotated about z that span "
                           "the cylinder's height, and cylinders whose axes lie in one "
                           "horizontal plane (a cylinder's axis must be horizontal for the last "
                           "two)");
    } else {
      const bool convex = !mjCOLLISIONFUNC[t1][t2] || t1 == mjGEOM_ELLIPSOID ||
                          t1 == mjGEOM_CYLINDER || t1 == mjGEOM_MESH || t2 == mjGEOM_ELLIPSOID ||
                          t2 == mjGEOM_CYLINDER || t2 == mjGEOM_MESH;
      return fail(why, what + " may collide" +
                           (convex ? ": MuJoCo tests that pair with its general convex solver "
                                     "(libccd), which the planar checker does not reproduce"
                                   : ": the planar checker supports moving spheres and "
                                     "capsules against spheres, capsules and fixed boxes "
                                     "and planes"));
    }
    Pair pair;
    pair.a = geomOf(g1);
    pair.b = geomOf(g2);
    pair.kind = kind;
    pair.sorted = c.sorted;
    pairs.push_back(std::move(pair));
  }

  // The model's extent sets the band.
  const std::size_t dof = arm.size();
  sweep.assign(dof, 0.0);
  double extent = 1.0;
  for (const Geom& g : geoms) {
    if (g.body < 0) {
      extent = std::max(extent, norm(g.pos) + g.rbound);
      continue;
    }
    const double* anchor = d->xanchor + 3 * g.root_joint;
    extent = std::max(extent, norm(vec(anchor)) + reach(m, g.id, g.root_joint) +
                                  std::abs(g.pos.z - anchor[2]) + g.rbound);
    for (std::size_t j = 0; j < dof; ++j) {
      if (g.joints & (std::uint32_t{1} << j)) {
        sweep[j] = std::max(sweep[j], reach(m, g.id, static_cast<int>(j)));
      }
    }
  }
  tol.scale = extent;
  tol.band = kSortedBand * extent;

  // Per pair: the bounding-sphere filters, which joints move it and how fast; pairs that
  // can never meet (a fixed geom beyond everything the moving one can reach) are dropped.
  std::vector<Pair> kept;
  for (Pair& p : pairs) {
    const Geom& a = geoms[p.a];
    const Geom& b = geoms[p.b];
    p.tol = {(p.sorted ? kSortedBand : kBand) * extent, extent};
    // MuJoCo 2.2.2's collision table sends these through mjc_Convex (libccd).
    if (p.kind == Kind::kSphereCylinder || p.kind == Kind::kCylinderCylinder ||
        p.kind == Kind::kCylinderBox) {
      const double inner = inradius(a.type, a.size) + inradius(b.type, b.size);
      p.tol.band = std::max(p.tol.band, contact::convexBand(m->opt.mpr_tolerance, inner));
      tol.band = std::max(tol.band, p.tol.band);
    }
    if (p.kind == Kind::kCylinderBox) {
      // The 2D reduction needs the box to reach past the cylinder above and below.
      const double over = std::min(b.pos.z + b.size[2] - (a.pos.z + a.size[0]),
                                   a.pos.z - a.size[0] - (b.pos.z - b.size[2]));
      if (!(over > 2.0 * p.tol.band)) {
        return fail(why, describe(a.id) + " and " + describe(b.id) +
                             " may collide, and the box does not span the cylinder's height: "
                             "the planar checker does not reproduce MuJoCo's general convex "
                             "solver (libccd) there");
      }
    }
    p.sure_gap = contact::sureGap(p.tol);
    p.sphere_filter = a.rbound > 0 && b.rbound > 0;
    p.plane_filter = a.type == mjGEOM_PLANE && b.rbound > 0;
    const double sum = a.rbound + b.rbound;
    p.rbound_sum = sum;
    const double band = p.tol.band;
    p.filter_in2 = sum > band ? (sum - band) * (sum - band) : 0.0;
    p.filter_out2 = (sum + band) * (sum + band);
    p.joints = a.joints ^ b.joints;
    p.inv_reach.assign(dof, 0.0);
    p.reach.assign(dof, 0.0);
    p.min_inv_reach = kInfinity;
    for (std::size_t j = 0; j < dof; ++j) {
      if (!(p.joints & (std::uint32_t{1} << j))) continue;
      const Geom& moved = (a.joints & (std::uint32_t{1} << j)) ? a : b;
      p.reach[j] = reach(m, moved.id, static_cast<int>(j));
      p.inv_reach[j] = 1.0 / p.reach[j];
      p.min_inv_reach = std::min(p.min_inv_reach, p.inv_reach[j]);
    }
    p.max_reach = 1.0 / p.min_inv_reach;
    const bool one_fixed = (a.body < 0) != (b.body < 0);
    if (one_fixed && p.sphere_filter) {
      const Geom& fixed = a.body < 0 ? a : b;
      const Geom& moving = a.body < 0 ? b : a;
      const double* anchor = d->xanchor + 3 * moving.root_joint;
      const double planar = std::hypot(fixed.pos.x - anchor[0], fixed.pos.y - anchor[1]);
      const double vertical = std::abs(fixed.pos.z - moving.pos.z);
      const double limit = reach(m, moving.id, moving.root_joint) + fixed.rbound + tol.band;
      if (planar > limit || vertical > moving.rbound + fixed.rbound + tol.band) continue;
    }
    kept.push_back(std::move(p));
  }
  pairs = std::move(kept);
  // The groups, fewest joints first (the memoised ones first: an answer from the memo can
  // end a query before any pose is computed), and their runs: the fixed geoms' boxes by
  // their left sides, so that a scan can stop (firstMeeting()), the others in the Kind
  // order (the cheap tests first).
  auto used = [&](const Pair& p) { return geoms[p.a].joints | geoms[p.b].joints; };
  auto moving = [&](const Pair& p) { return geoms[p.a].body >= 0 ? p.a : p.b; };
  auto fixedOther = [&](const Pair& p) { return geoms[p.a].body < 0 || geoms[p.b].body < 0; };
  auto grownBox = [&](const Pair& p) {
    const Geom& other = geoms[p.a == moving(p) ? p.b : p.a];
    const geometry::PlanarBounds b =
        boundsAt(other, other.pos, {other.mat[2], other.mat[5], other.mat[8]});
    return geometry::PlanarBounds{b.x0 - p.sure_gap, b.x1 + p.sure_gap, b.y0 - p.sure_gap,
                                  b.y1 + p.sure_gap};
  };
  std::stable_sort(pairs.begin(), pairs.end(), [&](const Pair& x, const Pair& y) {
    const std::uint32_t jx = used(x), jy = used(y);
    if (jx != jy) return bitCount(jx) != bitCount(jy) ? bitCount(jx) < bitCount(jy) : jx < jy;
    if (fixedOther(x) != fixedOther(y)) return fixedOther(x);
    if (moving(x) != moving(y)) return moving(x) < moving(y);
    if (fixedOther(x)) return grownBox(x).x0 < grownBox(y).x0;
    return x.kind < y.kind;
  });
  const std::uint32_t all = dof == 32 ? ~0u : (std::uint32_t{1} << dof) - 1;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Pair& p = pairs[k];
    const std::uint32_t joints_used = used(p);
    if (groups.empty() || groups.back().joints != joints_used) {
      Group group;
      group.joints = joints_used;
      for (int j = 0; j < 32 && joints_used != all; ++j) {
        if (joints_used == std::uint32_t{1} << j) group.key = j;
      }
      groups.push_back(std::move(group));
    }
    std::vector<Run>& runs = groups.back().runs;
    if (runs.empty() || runs.back().moving != moving(p) || runs.back().fixed != fixedOther(p)) {
      runs.push_back({moving(p), fixedOther(p), k, k});
    }
    runs.back().end = k + 1;
    grown.push_back(fixedOther(p) ? grownBox(p) : geometry::PlanarBounds{});
  }
  for (Body& body : bodies) {
    body.place_begin = placements.size();
    for (int g : body.geoms) {
      const Geom& geom = geoms[g];
      const double half = geom.type == mjGEOM_SPHERE ? 0.0 : geom.size[1];
      placements.push_back({g, geom.local_pos, geom.local_axis, half, geom.size[0]});
    }
    body.place_end = placements.size();
  }

  return true;
}

bool PlanarArmChecker::supports(const Scene& scene, std::string* why) {
  Model model;
  const DataPtr data(mj_makeData(&scene.model()));
  return model.build(scene, data.get(), why);
}

PlanarArmChecker::PlanarArmChecker(std::shared_ptr<const Scene> scene) : scene_(std::move(scene)) {
  auto model = std::make_unique<Model>();
  std::string why;
  const DataPtr data(mj_makeData(&scene_->model()));
  if (!model->build(*scene_, data.get(), &why)) {
    throw SceneError(scene_->source().describe() + ": the native checker does not fit: " + why);
  }
  pose_ = std::make_unique<Pose>();
  const std::size_t nb = model->bodies.size(), ng = model->geoms.size();
  pose_->frames.resize(nb);
  pose_->geoms.resize(ng);
  for (std::size_t g = 0; g < ng; ++g) {
    const Model::Geom& geom = model->geoms[g];
    Pose::Placed& placed = pose_->geoms[g];
    placed.center = geom.pos;
    placed.axis = {geom.mat[2], geom.mat[5], geom.mat[8]};
    placed.bounds = Model::boundsAt(geom, placed.center, placed.axis);
  }
  pose_->trig.assign(std::size_t{1} << kTrigBits, {bitsOf(0.0), std::cos(0.0), std::sin(0.0)});
  for (const Model::Group& group : model->groups) {
    pose_->memo.emplace_back(group.key >= 0 ? std::size_t{2} << kMemoBits : 0, Pose::kNoVerdict);
  }
  pose_->joint_q.resize(dof());
  pose_->last_radians.resize(dof());
  model_ = std::move(model);

  // Pairs that no joint moves keep one distance: measure it once.
  std::vector<double> q0(dof(), 0.0);
  computePoses(q0.data());
  double constant = kInfinity;
  for (const Model::Pair& p : model_->pairs) {
    if (p.joints == 0) constant = std::min(constant, model_->distance(*pose_, p) - p.tol.band);
  }
  constant_clear_ = constant > 0.0;  // false for NaN
}

PlanarArmChecker::~PlanarArmChecker() = default;

std::size_t PlanarArmChecker::dof() const { return scene_->dof(); }
double PlanarArmChecker::band() const { return model_->tol.band; }
std::size_t PlanarArmChecker::pairCount() const { return model_->pairs.size(); }
double PlanarArmChecker::sweepBound(std::size_t joint) const { return model_->sweep.at(joint); }

geometry::PlanarBounds PlanarArmChecker::Model::boundsAt(const Geom& g, Vec3 c, Vec3 axis) {
  switch (g.type) {
    case mjGEOM_SPHERE:
      return geometry::segmentBounds(c, axis, 0.0, g.size[0]);
    case mjGEOM_CAPSULE:
    case mjGEOM_CYLINDER:
      return geometry::segmentBounds(c, axis, g.size[1], g.size[0]);
    case mjGEOM_BOX:
      return geometry::boxBounds(c, g.mat, vec(g.size));
    default:  // planes
      return {-kInfinity, kInfinity, -kInfinity, kInfinity};
  }
}

void PlanarArmChecker::computeFrames(const double* q, std::uint32_t skipped) {
  const Model& m = *model_;
  Pose& p = *pose_;
  Pose::Frame* frames = p.frames.data();
  double* joint_q = p.joint_q.data();
  std::uint32_t changed = 0;  // the joints whose values differ from joint_q
  for (std::size_t j = 0, n = p.joint_q.size(); j < n; ++j) {
    const std::uint32_t bit = std::uint32_t{1} << j;
    if (!(skipped & bit) && bitsOf(q[j]) != bitsOf(joint_q[j])) {
      joint_q[j] = q[j];
      changed |= bit;
    }
  }
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    const Model::Body& body = m.bodies[i];
    Pose::Frame& frame = frames[i];
    if (body.chain & skipped) {
      frame.stale = true;  // its parent may move meanwhile
      continue;
    }
    // A body whose chain of joints keeps its values, and whose parent is where it was,
    // keeps its pose.
    const bool moved =
        frame.stale || (body.chain & changed) || (body.parent >= 0 && frames[body.parent].moved);
    frame.moved = moved;
    if (!moved) continue;
    Vec3 origin;
    double angle;
    if (body.parent < 0) {
      origin = body.offset;
      angle = body.angle;
    } else {
      const Pose::Frame& parent = frames[body.parent];
      origin = parent.origin + rotate(parent.cos, parent.sin, body.offset);
      angle = parent.angle + body.angle;
    }
    if (!body.offset_joints) {
      for (int j = body.joint_begin; j < body.joint_end; ++j) {
        const Model::Joint& joint = m.joints[j];
        angle += joint.sign * (q[joint.q] - joint.q0);
      }
    } else {
      // MuJoCo turns the body about each joint's anchor in turn.
      for (int j = body.joint_begin; j < body.joint_end; ++j) {
        const Model::Joint& joint = m.joints[j];
        const Pose::Trig& before = p.trigOf(angle);
        const Vec3 anchor = origin + rotate(before.cos, before.sin, joint.pos);
        angle += joint.sign * (q[joint.q] - joint.q0);
        const Pose::Trig& after = p.trigOf(angle);
        origin = anchor - rotate(after.cos, after.sin, joint.pos);
      }
    }
    const Pose::Trig& t = p.trigOf(angle);
    frame.origin = origin;
    frame.angle = angle;
    frame.cos = t.cos;
    frame.sin = t.sin;
    frame.stale = false;
    frame.placed = false;
  }
}

void PlanarArmChecker::place(std::size_t body) {
  const Model& m = *model_;
  Pose& p = *pose_;
  Pose::Frame& frame = p.frames[body];
  if (frame.placed) return;
  const double c = frame.cos, sn = frame.sin;
  const Model::Body& b = m.bodies[body];
  for (std::size_t k = b.place_begin; k < b.place_end; ++k) {
    const Model::Placement& place = m.placements[k];
    const Vec3 center = frame.origin + rotate(c, sn, place.local_pos);
    const Vec3 axis = rotate(c, sn, place.local_axis);
    Pose::Placed& placed = p.geoms[place.geom];
    placed.center = center;
    placed.axis = axis;
    placed.bounds = geometry::segmentBounds(center, axis, place.half, place.radius);
    placed.outline_stale = true;
  }
  frame.placed = true;
}

void PlanarArmChecker::computePoses(const double* q) {
  computeFrames(q, 0);
  for (std::size_t i = 0; i < model_->bodies.size(); ++i) place(i);
}

const geometry::Rectangle& PlanarArmChecker::Model::outline(Pose& pose, int g) const {
  Pose::Placed& placed = pose.geoms[g];
  if (placed.outline_stale) {
    const Geom& geom = geoms[g];
    const Vec3 c = placed.center;
    placed.outline =
        geom.type == mjGEOM_CYLINDER
            ? contact::cylinderShadow(c, placed.axis, geom.size[1], geom.size[0])
            : geometry::Rectangle{c.x, c.y, geom.mat[0], geom.mat[3], geom.size[0], geom.size[1]};
    placed.outline_stale = false;
  }
  return placed.outline;
}

contact::Verdict PlanarArmChecker::Model::test(Pose& pose, const Pair& pair) const {
  using contact::Verdict;
  const Geom& a = geoms[pair.a];
  const Geom& b = geoms[pair.b];
  const Vec3 ca = pose.geoms[pair.a].center, cb = pose.geoms[pair.b].center;
  const Vec3 &xa = pose.geoms[pair.a].axis, &xb = pose.geoms[pair.b].axis;
  // mj_collideGeoms' filters before the pair function: bounding spheres, and the distance
  // of the other geom's centre above a plane.
  bool filter_edge = false;
  if (pair.sphere_filter) {
    const double d2 = norm2(ca - cb);
    if (d2 > pair.filter_out2) return Verdict::kSeparate;
    filter_edge = d2 >= pair.filter_in2;
  }
  if (pair.plane_filter) {
    const double height = dot(cb - ca, xa);
    if (height > b.rbound + pair.tol.band) return Verdict::kSeparate;
    filter_edge = filter_edge || height >= b.rbound - pair.tol.band;
  }
  // A capsule's bounding sphere is loose: every contact MuJoCo reports is between points
  // of the two geoms, so a box or capsule whose bounding sphere stays clear of the
  // capsule's axis by its radius has none.
  if (pair.kind == Kind::kCapsuleBox || pair.kind == Kind::kCapsuleCapsule) {
    const double reach = a.size[0] + b.rbound + pair.tol.band;
    if (geometry::pointSegmentDistance2(cb, ca, a.size[1] * xa) > reach * reach) {
      return Verdict::kSeparate;
    }
  }
  Verdict v = Verdict::kUnsure;
  switch (pair.kind) {
    case Kind::kSphereSphere:
      v = contact::sphereSphere(ca, a.size[0], cb, b.size[0], pair.tol);
      break;
    case Kind::kSphereCapsule:
      v = contact::sphereCapsule(ca, a.size[0], cb, xb, b.size[1], b.size[0], pair.tol);
      break;
    case Kind::kCapsuleCapsule:
      v = contact::capsuleCapsule(ca, xa, a.size[1], a.size[0], cb, xb, b.size[1], b.size[0],
                                  pair.tol);
      break;
    case Kind::kSphereBox:
      v = contact::sphereBox(ca, a.size[0], cb, b.mat, vec(b.size), pair.tol);
      break;
    case Kind::kCapsuleBox:
      v = contact::capsuleBox(ca, xa, a.size[1], a.size[0], cb, b.mat, vec(b.size), pair.tol);
      break;
    case Kind::kPlaneSphere:
      v = contact::planeSphere(ca, xa, cb, b.size[0], pair.tol);
      break;
    case Kind::kPlaneCapsule:
      v = contact::planeCapsule(ca, xa, cb, xb, b.size[1], b.size[0], pair.tol);
      break;
    case Kind::kSphereCylinder:
      v = contact::sphereCylinder(ca, a.size[0], cb, xb, b.size[1], b.size[0], pair.tol);
      break;
    case Kind::kPlaneCylinder:
      v = contact::planeCylinder(ca, xa, cb, xb, b.size[1], b.size[0], pair.tol);
      break;
    case Kind::kCylinderCylinder:
      v = contact::cylinderCylinder(outline(pose, pair.a), outline(pose, pair.b), pair.tol);
      break;
    case Kind::kCylinderBox:
      v = contact::cylinderBox(outline(pose, pair.a), outline(pose, pair.b), pair.tol);
      break;
  }
  // A contact MuJoCo's filter might have dropped.
  return filter_edge && v == Verdict::kTouch ? Verdict::kUnsure : v;
}

double PlanarArmChecker::Model::distance(Pose& pose, const Pair& pair, double enough) const {
  const Geom& a = geoms[pair.a];
  const Geom& b = geoms[pair.b];
  const Vec3 ca = pose.geoms[pair.a].center, cb = pose.geoms[pair.b].center;
  const Vec3 &xa = pose.geoms[pair.a].axis, &xb = pose.geoms[pair.b].axis;
  switch (pair.kind) {
    case Kind::kSphereSphere:
      return norm(ca - cb) - a.size[0] - b.size[0];
    case Kind::kSphereCapsule:
      return std::sqrt(geometry::pointSegmentDistance2(ca, cb, b.size[1] * xb)) - a.size[0] -
             b.size[0];
    case Kind::kCapsuleCapsule:
      return std::sqrt(geometry::segmentSegmentDistance2(ca, a.size[1] * xa, cb, b.size[1] * xb)) -
             a.size[0] - b.size[0];
    case Kind::kSphereBox: {
      const Vec3 p = geometry::toFrame(b.mat, ca - cb);
      return norm(geometry::clampToBox(p, vec(b.size)) - p) - a.size[0];
    }
    case Kind::kCapsuleBox: {
      const Vec3 p = geometry::toFrame(b.mat, ca - cb);
      const Vec3 h = a.size[1] * geometry::toFrame(b.mat, xa);
      const Vec3 size = vec(b.size);
      const double gap = std::sqrt(geometry::segmentBoxGap2(p, h, size)) - a.size[0];
      if (gap >= enough) return gap;
      if (!geometry::segmentMeetsBox(p, h, size, enough + a.size[0])) return enough;
      return std::sqrt(geometry::segmentBoxDistance2(p, h, size)) - a.size[0];
    }
    case Kind::kPlaneSphere:
      return dot(cb - ca, xa) - b.size[0];
    case Kind::kPlaneCapsule: {
      const Vec3 h = b.size[1] * xb;
      const Vec3 n = xa;
      return std::min(dot(cb + h - ca, n), dot(cb - h - ca, n)) - b.size[0];
    }
    // The cylinder pairs' distances are exact (see primitive_contacts.h for the 2D ones).
    case Kind::kSphereCylinder:
      return geometry::pointCylinderDistance(ca, cb, xb, b.size[1], b.size[0]) - a.size[0];
    case Kind::kPlaneCylinder:
      return geometry::planeCylinderDistance(ca, xa, cb, xb, b.size[1], b.size[0]);
    case Kind::kCylinderCylinder:
    case Kind::kCylinderBox:
      return geometry::rectangleDistance(outline(pose, pair.a), outline(pose, pair.b));
  }
  return -kInfinity;
}

PlanarArmChecker::Verdict PlanarArmChecker::classifyGroup(std::size_t g) {
  const Model& m = *model_;
  Pose& p = *pose_;
  auto placeGeom = [&](int geom) {  // fixed geoms keep their places
    if (m.geoms[geom].body >= 0) place(static_cast<std::size_t>(m.geoms[geom].body));
  };
  bool unsure = false;
  for (const Model::Run& run : m.groups[g].runs) {
    // Boxes around the geoms, apart by more than the pair's sure gap: it answers kSeparate,
    // whatever MuJoCo's bounding spheres say. Cheaper than those, and tighter for long links.
    placeGeom(run.moving);
    const geometry::PlanarBounds box = p.geoms[run.moving].bounds;
    const geometry::PlanarBounds* grown = m.grown.data();
    for (std::size_t k = run.begin; k < run.end; ++k) {
      if (run.fixed) {
        k = firstMeeting(box, grown, k, run.end);  // boxes grown by the sure gap
        if (k == run.end) break;
      }
      const Model::Pair& pair = m.pairs[k];
      if (!run.fixed) {
        const int other = pair.a == run.moving ? pair.b : pair.a;
        placeGeom(other);
        if (geometry::apart(box, p.geoms[other].bounds, pair.sure_gap)) continue;
      }
      const contact::Verdict v = m.test(p, pair);
      if (v == contact::Verdict::kTouch) return Verdict::kColliding;
      unsure = unsure || v == contact::Verdict::kUnsure;
    }
  }
  return unsure ? Verdict::kUncertain : Verdict::kFree;
}

PlanarArmChecker::Verdict PlanarArmChecker::classifyAt(const double* q, std::uint32_t skipped) {
  const Model& m = *model_;
  Pose& p = *pose_;
  bool posed = false, unsure = false;
  for (std::size_t g = 0; g < m.groups.size(); ++g) {
    const Model::Group& group = m.groups[g];
    if (group.joints & skipped) continue;
    std::uint64_t* memo = nullptr;
    if (group.key >= 0) {
      // The group's answer depends on its joint's value alone: memoised by its bits.
      const std::uint64_t key = bitsOf(q[group.key]);
      memo = p.memo[g].data() + 2 * ((key * kHashMultiplier) >> (64 - kMemoBits));
      if (memo[0] != Pose::kNoVerdict && memo[1] == key) {
        const auto v = static_cast<Verdict>(memo[0]);
        if (v == Verdict::kColliding) return v;
        unsure = unsure || v == Verdict::kUncertain;
        continue;
      }
      memo[0] = Pose::kNoVerdict;  // until the verdict for the new key is in
      memo[1] = key;
    }
    if (!posed) {
      computeFrames(q, skipped);  // the geoms are placed as their groups need them
      posed = true;
    }
    const Verdict v = classifyGroup(g);
    if (memo) memo[0] = static_cast<std::uint64_t>(v);
    if (v == Verdict::kColliding) return v;
    unsure = unsure || v == Verdict::kUncertain;
  }
  return unsure ? Verdict::kUncertain : Verdict::kFree;
}

PlanarArmChecker::Verdict PlanarArmChecker::classify(const double* q) { return classifyAt(q, 0); }

PlanarArmChecker::Verdict PlanarArmChecker::classifyUnscreened(const double* q) {
  computePoses(q);
  bool unsure = false;
  for (const Model::Pair& pair : model_->pairs) {
    const contact::Verdict v = model_->test(*pose_, pair);
    if (v == contact::Verdict::kTouch) return Verdict::kColliding;
    unsure = unsure || v == contact::Verdict::kUnsure;
  }
  return unsure ? Verdict::kUncertain : Verdict::kFree;
}

CollisionChecker& PlanarArmChecker::fallback() {
  ++fallbacks_;
  if (!fallback_) fallback_ = std::make_unique<CollisionChecker>(scene_);
  return *fallback_;
}

bool PlanarArmChecker::isColliding(const double* q) {
  ++collision_checks_;
  const Verdict v = classifyAt(q, 0);
  if (v != Verdict::kUncertain) return v == Verdict::kColliding;
  return fallback().isColliding(q);
}

bool PlanarArmChecker::isPrefixColliding(const double* q, std::size_t joints) {
  ++collision_checks_;
  // Element by element: assign() and copy() of four doubles were library calls, 10 % of a
  // prefix breadth-first search's time (perf), which makes millions of these queries.
  const std::size_t n = dof();
  prefix_q_.resize(n);
  for (std::size_t i = 0; i < n; ++i) prefix_q_[i] = i < joints ? q[i] : 0.0;
  const std::uint32_t later = joints >= 32 ? 0u : ~((std::uint32_t{1} << joints) - 1);
  const Verdict v = classifyAt(prefix_q_.data(), later);
  if (v != Verdict::kUncertain) return v == Verdict::kColliding;
  // As isColliding: MuJoCo's answer where rounding could tip it, so both checkers give
  // the same heuristic and hence the same plans.
  return fallback().isPrefixColliding(prefix_q_.data(), joints);
}

std::array<double, 3> PlanarArmChecker::endEffector(const double* q) {
  computeFrames(q, 0);
  const int b = model_->site_body;
  const Pose::Frame& frame = pose_->frames[b];
  const Vec3 p = frame.origin + rotate(frame.cos, frame.sin, model_->site_pos);
  return {p.x, p.y, p.z};
}

double PlanarArmChecker::clearance(const double* q) {
  ++clearance_queries_;
  computePoses(q);
  double c = kInfinity;
  for (const Model::Pair& p : model_->pairs) {
    c = std::min(c, model_->distance(*pose_, p) - p.tol.band);
    if (std::isnan(c)) return kUnknownClearance;
  }
  return c;
}

double PlanarArmChecker::distance(const double* q) {
  computePoses(q);
  double d = kInfinity;
  for (const Model::Pair& p : model_->pairs) d = std::min(d, model_->distance(*pose_, p));
  return d;
}

void PlanarArmChecker::jointClearance(const double* q, double horizon, double* radians) {
  const std::size_t n = dof();
  Pose& pose = *pose_;
  // The lattice asks once per edge out of a configuration, and those come in a row. Element
  // by element, as isPrefixColliding: memcmp and assign() of four doubles were library
  // calls (perf: memcmp alone 1.3 % of a long 4-link search).
  bool same = pose.last_horizon == horizon && pose.last_q.size() == n;
  for (std::size_t j = 0; same && j < n; ++j) same = bitsOf(pose.last_q[j]) == bitsOf(q[j]);
  if (same) {
    for (std::size_t j = 0; j < n; ++j) radians[j] = pose.last_radians[j];
    return;
  }
  if (anchorCertifies(q, horizon)) {
    // Every joint may turn past the horizon, which is all the caller asks.
    std::fill(radians, radians + n, horizon);
  } else {
    computeJointClearance(q, horizon, radians);
  }
  pose.last_q.resize(n);
  for (std::size_t j = 0; j < n; ++j) pose.last_q[j] = q[j];
  pose.last_horizon = horizon;
  for (std::size_t j = 0; j < n; ++j) pose.last_radians[j] = radians[j];
}

bool PlanarArmChecker::anchorCertifies(const double* q, double horizon) {
  // A joint turned by theta moves no point of a geom farther than reach x theta, so each
  // pair's distance at q is at least its distance at the anchor less the sum over joints of
  // reach x |q - anchor|; the pair then lets every joint turn past the horizon if that is
  // at least horizon x max_reach. A lattice search often expands neighbours one after
  // another, so many of its queries are a step or two from the last computed one (half of
  // a 4-link A* search's were answered so, a twentieth of a WA* w = 5 search's), and away
  // from the obstacles this answers them for a loop over the pairs instead of distances.
  Pose& pose = *pose_;
  if (pose.anchor_q.empty() || !(pose.anchor_horizon == horizon)) return false;
  const std::size_t n = dof();
  std::array<double, 32> moved{};  // at most 32 joints (Model::build)
  for (std::size_t j = 0; j < n; ++j) moved[j] = std::abs(q[j] - pose.anchor_q[j]);
  const std::vector<Model::Pair>& pairs = model_->pairs;
  const auto holds = [&](std::size_t k) {
    const Model::Pair& p = pairs[k];
    if (p.joints == 0) return true;  // nothing moves it: constant_clear_ has its answer
    double shift = 0.0;
    for (std::size_t j = 0; j < n; ++j) shift += moved[j] * p.reach[j];
    const double enough = horizon * p.max_reach;
    if (pose.anchor_far[k]) {
      // The centres were this far apart: the geoms, within their bounding spheres, at least
      // that less the radii, the band and the shift.
      const double apart = enough + p.tol.band + p.rbound_sum + shift;
      return pose.anchor_d[k] >= apart * apart;
    }
    return pose.anchor_d[k] - shift >= enough;
  };
  // The pair that failed last is tried first: a failure is usually the same near pair
  // again, and then costs one pair instead of a walk to it (the answer is the same).
  const std::size_t first = pose.anchor_failed < pairs.size() ? pose.anchor_failed : 0;
  if (!holds(first)) return false;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (k != first && !holds(k)) {
      pose.anchor_failed = k;
      return false;
    }
  }
  return true;
}

void PlanarArmChecker::computeJointClearance(const double* q, double horizon, double* radians) {
  const std::size_t n = dof();
  Pose& pose = *pose_;
  ++clearance_queries_;
  computePoses(q);
  const std::vector<Model::Pair>& pairs = model_->pairs;
  pose.anchor_d.resize(pairs.size());
  pose.anchor_far.resize(pairs.size());
  if (!(pose.far_horizon == horizon)) {
    pose.far2.resize(pairs.size());
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const Model::Pair& p = pairs[k];
      // Pairs nothing moves never limit a joint (-inf: always far).
      const double apart = horizon * p.max_reach + p.tol.band + p.rbound_sum;
      pose.far2[k] = p.joints == 0 ? -kInfinity : p.sphere_filter ? apart * apart : kInfinity;
    }
    pose.far_horizon = horizon;
  }
  std::fill(radians, radians + n, kInfinity);
  bool clear = constant_clear_;
  std::uint32_t capped = 0;  // joints some far pair limits to (at least) the horizon
  // In locals: the char stores to anchor_far may alias anything, and made the compiler
  // reload every vector's data pointer at each pair (perf: a third of this function).
  const Pose::Placed* placed = pose.geoms.data();
  const double* far2 = pose.far2.data();
  double* anchor_d = pose.anchor_d.data();
  char* anchor_far = pose.anchor_far.data();
  // First every pair's centres, without a branch: a pair this far apart (by its bounding
  // spheres) lets every joint turn past the horizon, how much farther does not matter.
  // Most pairs are, and which ones is a branch that predictors often guess wrong.
  const std::size_t count = pairs.size();
  const Model::Pair* pair = pairs.data();
  for (std::size_t k = 0; k < count; ++k) {
    const Model::Pair& p = pair[k];
    const double centres2 = norm2(placed[p.a].center - placed[p.b].center);
    const bool far = centres2 >= far2[k];
    capped |= far ? p.joints : 0;
    anchor_far[k] = far;
    anchor_d[k] = centres2;
  }
  // Then the near ones' distances (if a pair is not clear nothing below is used: no anchor).
  for (std::size_t k = 0; k < count; ++k) {
    if (anchor_far[k]) continue;
    const Model::Pair& p = pair[k];
    const double enough = horizon * p.max_reach + p.tol.band;
    // At least the distance (Model::distance's answers never exceed it), less the band.
    const double d = model_->distance(pose, p, enough) - p.tol.band;
    if (!(d > 0.0)) {
      clear = false;
      break;
    }
    anchor_d[k] = d;
    for (std::size_t j = 0; j < n; ++j) {
      if (p.inv_reach[j] > 0.0) radians[j] = std::min(radians[j], d * p.inv_reach[j]);
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    if (!clear) {
      radians[j] = 0.0;
    } else if (capped & (std::uint32_t{1} << j)) {
      radians[j] = std::min(radians[j], horizon);
    }
  }
  // Where a pair is not clear, no later query can be bounded from here.
  if (clear) {
    pose.anchor_q.assign(q, q + n);
    pose.anchor_horizon = horizon;
  } else {
    pose.anchor_q.clear();
  }
}

}  // namespace mpm::mujoco
