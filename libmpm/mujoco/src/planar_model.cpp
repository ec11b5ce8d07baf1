// The planar checker's model, built once from MJCF: the moving bodies and their joints, the
// geoms and the pairs MuJoCo could test (what each is, its band, its filters, how far its
// joints move it), in the groups and runs the queries walk.
#include "planar_model.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "collision_pairs.h"
#include "geometry_3d.h"
#include "planar_pose.h"
#include "primitive_contacts.h"

namespace mpm::mujoco {

using geometry::dot;
using geometry::norm;
using geometry::Vec3;
using planar::kInfinity;
using planar::vec;

namespace {

// How far from exact a frame may be and still count as rotated about z only: its effect on
// positions stays far below the band.
constexpr double kPlanarTolerance = 1e-12;
// The band, relative to the model's extent: answers this near a contact are left to
// MuJoCo. Our positions differ from MuJoCo's by ~1e-15 of the extent. Pairs MuJoCo's
// broadphase finds by sorting bounding boxes in single precision (relative error 6e-8) may
// be skipped by it when they penetrate by less than about 1e-7 of the extent.
constexpr double kBand = 1e-11;
constexpr double kSortedBand = 1e-6;

int bitCount(std::uint32_t x) {
  int n = 0;
  for (; x; x &= x - 1) ++n;
  return n;
}

double planarNorm(Vec3 p) { return std::hypot(p.x, p.y); }

// `mat` applied to v.
Vec3 apply(const double* mat, Vec3 v) {
  return {mat[0] * v.x + mat[1] * v.y + mat[2] * v.z, mat[3] * v.x + mat[4] * v.y + mat[5] * v.z,
          mat[6] * v.x + mat[7] * v.y + mat[8] * v.z};
}

// The frame `mat` (world) in the plane frame.
void toPlane(const planar::PlaneFrame& plane, const double* mat, double* out) {
  if (plane.identity) {
    std::copy(mat, mat + 9, out);
  } else {
    mju_mulMatMat(out, plane.rot, mat, 3, 3, 3);
  }
}

// The plane frame for hinges about the unit vector n (n.z >= 0): the shortest turn that
// takes n to z; none if n is z already.
planar::PlaneFrame planeFrameFor(Vec3 n) {
  planar::PlaneFrame plane;
  if (std::abs(n.x) <= kPlanarTolerance && std::abs(n.y) <= kPlanarTolerance) return plane;
  // Rodrigues: I + [v]x + [v]x^2 / (1 + c), with v = n x z and c = n . z >= 0.
  const double vx = n.y, vy = -n.x, k = 1.0 / (1.0 + n.z);
  const double r[9] = {1.0 - k * vy * vy,
                       k * vx * vy,
                       vy,
                       k * vx * vy,
                       1.0 - k * vx * vx,
                       -vx,
                       -vy,
                       vx,
                       1.0 - k * (vx * vx + vy * vy)};
  std::copy(r, r + 9, plane.rot);
  plane.identity = false;
  return plane;
}

// Whether the frame is rotated about z only.
bool isZRotation(const double* mat) {
  return std::abs(mat[2]) <= kPlanarTolerance && std::abs(mat[5]) <= kPlanarTolerance &&
         std::abs(mat[6]) <= kPlanarTolerance && std::abs(mat[7]) <= kPlanarTolerance &&
         mat[8] >= 1.0 - kPlanarTolerance;
}

// The axis of a frame that is z or -z, if the others are horizontal; else -1.
int verticalAxis(const double* mat) {
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    if (std::abs(mat[6 + k]) >= 1.0 - kPlanarTolerance && std::abs(mat[k]) <= kPlanarTolerance &&
        std::abs(mat[3 + k]) <= kPlanarTolerance && std::abs(mat[6 + i]) <= kPlanarTolerance &&
        std::abs(mat[6 + j]) <= kPlanarTolerance) {
      return k;
    }
  }
  return -1;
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

}  // namespace

// An upper bound on the planar distance between joint `joint`'s axis and any point of
// geom `geom`, over all configurations: lengths along the chain in the plane frame (turns
// about z keep them) plus the geom's bounding radius.
double PlanarArmChecker::Model::reach(const mjModel* m, const Geom& geom, int joint) const {
  // Arm joint j is MuJoCo joint j and joints[j] (Scene: every joint is an arm joint).
  const int joint_body = m->jnt_bodyid[joint];
  const Body& first = bodies[body_index[joint_body]];
  double sum = planarNorm(joints[joint].pos);
  for (int k = joint + 1; k < first.joint_end; ++k) sum += 2.0 * planarNorm(joints[k].pos);
  for (int b = m->geom_bodyid[geom.id]; b != joint_body; b = m->body_parentid[b]) {
    const Body& body = bodies[body_index[b]];
    sum += planarNorm(body.offset);
    for (int k = body.joint_begin; k < body.joint_end; ++k) sum += 2.0 * planarNorm(joints[k].pos);
  }
  return sum + planarNorm(geom.local_pos) + geom.rbound;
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
  // The hinges' common axis n (the first joint's) and the plane frame that turns it to z.
  if (arm.empty()) return fail(why, "the arm has no joints");
  Vec3 n = (1.0 / norm(vec(d->xaxis))) * vec(d->xaxis);
  if (n.z < 0.0) n = -1.0 * n;  // pointing up: hinges about -z keep turning the other way
  const std::string first_joint = objectName(m, mjOBJ_JOINT, 0, "joint");
  plane = planeFrameFor(n);

  // Moving bodies: those with a joint on the way to the world body. Per body, how its
  // frame (Body) sits at qpos0: its angle in the plane frame, and whether MuJoCo's
  // orientation is folded into what it carries (`fold`: MuJoCo's body frame in its frame).
  struct Rest {
    double alpha = 0.0;
    bool folded = false;
    double fold[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  };
  std::vector<Rest> rest;
  auto carried = [&](int body, const double* local) {  // a vector of a body in its frame
    return body >= 0 && rest[body].folded ? apply(rest[body].fold, vec(local)) : vec(local);
  };
  body_index.assign(m->nbody, -1);
  for (int b = 1; b < m->nbody; ++b) {
    const int parent = m->body_parentid[b];
    const bool moving = m->body_jntnum[b] > 0 || body_index[parent] >= 0;
    if (!moving) continue;
    Body body;
    body.parent = body_index[parent];
    const Rest* up = body.parent >= 0 ? &rest[body.parent] : nullptr;
    if (!up) {
      double rotated[3];
      mju_rotVecMat(rotated, m->body_pos + 3 * b, d->xmat + 9 * parent);
      body.offset = plane.toPlane(vec(d->xpos + 3 * parent) + vec(rotated));
    } else {
      body.offset = carried(body.parent, m->body_pos + 3 * b);
    }
    double turned[9];  // its orientation at qpos0 in the plane frame
    toPlane(plane, d->xmat + 9 * b, turned);
    Rest r;
    const double* quat = m->body_quat + 4 * b;
    if (isZRotation(turned)) {
      r.alpha = std::atan2(turned[3], turned[0]);
      if (!up) {
        body.angle = r.alpha;
      } else if (!up->folded && std::abs(quat[1]) <= kPlanarTolerance &&
                 std::abs(quat[2]) <= kPlanarTolerance) {
        body.angle = 2.0 * std::atan2(quat[3], quat[0]);  // as written, not through xmat
      } else {
        body.angle = r.alpha - up->alpha;
      }
    } else {
      // Its frame starts as its parent's: fold = Rz(-alpha) turned.
      r.alpha = up ? up->alpha : 0.0;
      r.folded = true;
      body.angle = 0.0;
      const double c = std::cos(r.alpha), sn = std::sin(r.alpha);
      const double unturn[9] = {c, sn, 0.0, -sn, c, 0.0, 0.0, 0.0, 1.0};
      mju_mulMatMat(r.fold, unturn, turned, 3, 3, 3);
    }
    rest.push_back(r);
    body_index[b] = static_cast<int>(bodies.size());
    body.joint_begin = static_cast<int>(joints.size());
    body.offset_joints = false;
    for (int j = m->body_jntadr[b]; j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      const std::string jname = objectName(m, mjOBJ_JOINT, j, "joint");
      if (m->jnt_type[j] != mjJNT_HINGE) return fail(why, "joint '" + jname + "' is no hinge");
      // At qpos0; every frame then turns about n, which keeps the axes parallel to it.
      const Vec3 axis = vec(d->xaxis + 3 * j);
      const Vec3 off = axis - dot(axis, n) * n;
      if (norm(off) > kPlanarTolerance) {
        return fail(why, "joint '" + jname +
                             "' turns about an axis not parallel to that of joint '" + first_joint +
                             "' (the arm is not planar)");
      }
      const Vec3 pos = carried(body_index[b], m->jnt_pos + 3 * j);
      body.offset_joints = body.offset_joints || pos.x != 0.0 || pos.y != 0.0;
      joints.push_back({j, pos, dot(axis, n) > 0 ? 1.0 : -1.0, m->qpos0[m->jnt_qposadr[j]]});
    }
    body.joint_end = static_cast<int>(joints.size());
    body.chain = body.parent >= 0 ? bodies[body.parent].chain : 0;
    for (int j = m->body_jntadr[b]; j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      body.chain |= std::uint32_t{1} << j;
    }
    bodies.push_back(body);
  }

  site_body = body_index[m->site_bodyid[scene.siteId()]];
  if (site_body < 0) return fail(why, "the end-effector site does not move with the arm");
  site_pos = carried(site_body, m->site_pos + 3 * scene.siteId());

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
    geom.pos = plane.toPlane(vec(d->geom_xpos + 3 * g));
    toPlane(plane, d->geom_xmat + 9 * g, geom.mat);
    if (verticalAxis(geom.mat) >= 0) geom.up = verticalAxis(geom.mat);
    double local[9];
    mju_quat2Mat(local, m->geom_quat + 4 * g);
    const double local_axis[3] = {local[2], local[5], local[8]};
    geom.local_pos = carried(geom.body, m->geom_pos + 3 * g);
    geom.local_axis = carried(geom.body, local_axis);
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
  // A geom's frame and height in the plane frame. A cylinder's axis stays horizontal there if
  // it is at qpos0: moving frames turn about z.
  auto frameOf = [&](int g) {
    std::array<double, 9> mat;
    toPlane(plane, d->geom_xmat + 9 * g, mat.data());
    return mat;
  };
  auto height = [&](int g) { return plane.toPlane(vec(d->geom_xpos + 3 * g)).z; };
  auto horizontal = [&](int g) { return std::abs(frameOf(g)[8]) <= kPlanarTolerance; };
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
               std::abs(height(g1) - height(g2)) <= kPlanarTolerance) {
      kind = Kind::kCylinderCylinder;
    } else if (t1 == mjGEOM_CYLINDER && t2 == mjGEOM_BOX && !moving2 && horizontal(g1) &&
               verticalAxis(frameOf(g2).data()) >= 0) {
      kind = Kind::kCylinderBox;  // the box's height is checked below, with the band
    } else if (t1 == mjGEOM_CYLINDER || t2 == mjGEOM_CYLINDER) {
      return fail(why, what +
                           " may collide: MuJoCo tests that pair with its general convex "
                           "solver (libccd), which the planar checker replaces only for "
                           "cylinders against spheres, planes, boxes with an axis along the "
                           "hinges that span the cylinder's height along them, and cylinders "
                           "whose axes lie in one plane perpendicular to the hinges (a "
                           "cylinder's axis must be perpendicular to the hinges for the last "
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
    const Vec3 anchor = plane.toPlane(vec(d->xanchor + 3 * g.root_joint));
    extent = std::max(
        extent, norm(anchor) + reach(m, g, g.root_joint) + std::abs(g.pos.z - anchor.z) + g.rbound);
    for (std::size_t j = 0; j < dof; ++j) {
      if (g.joints & (std::uint32_t{1} << j)) {
        sweep[j] = std::max(sweep[j], reach(m, g, static_cast<int>(j)));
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
      const double half_height = b.size[b.up];
      const double over = std::min(b.pos.z + half_height - (a.pos.z + a.size[0]),
                                   a.pos.z - a.size[0] - (b.pos.z - half_height));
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
      p.reach[j] = reach(m, moved, static_cast<int>(j));
      p.inv_reach[j] = 1.0 / p.reach[j];
      p.min_inv_reach = std::min(p.min_inv_reach, p.inv_reach[j]);
    }
    p.max_reach = 1.0 / p.min_inv_reach;
    const bool one_fixed = (a.body < 0) != (b.body < 0);
    if (one_fixed && p.sphere_filter) {
      const Geom& fixed = a.body < 0 ? a : b;
      const Geom& moving = a.body < 0 ? b : a;
      const Vec3 anchor = plane.toPlane(vec(d->xanchor + 3 * moving.root_joint));
      const double planar = std::hypot(fixed.pos.x - anchor.x, fixed.pos.y - anchor.y);
      const double vertical = std::abs(fixed.pos.z - moving.pos.z);
      const double limit = reach(m, moving, moving.root_joint) + fixed.rbound + tol.band;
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

}  // namespace mpm::mujoco
