#include "mpm/mujoco/collision_checker.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <limits>

#include "collision_pairs.h"
#include "geometry_3d.h"

namespace mpm::mujoco {
namespace {

using geometry::Vec3;

constexpr int kAllLevels = std::numeric_limits<int>::max();

Vec3 vec(const double* p) { return {p[0], p[1], p[2]}; }

}  // namespace

CollisionChecker::CollisionChecker(std::shared_ptr<const Scene> scene)
    : scene_(std::move(scene)), data_(mj_makeData(&scene_->model())) {
  const mjModel& m = scene_->model();
  // Bodies come after their parents in MuJoCo's order, so one pass sees every ancestor.
  std::vector<int> body_level(m.nbody, 0);
  for (int b = 1; b < m.nbody; ++b) {
    body_level[b] = body_level[m.body_parentid[b]];
    for (int j = m.body_jntadr[b]; j >= 0 && j < m.body_jntadr[b] + m.body_jntnum[b]; ++j) {
      const auto& joints = scene_->joints();
      for (std::size_t i = 0; i < joints.size(); ++i) {
        if (joints[i].joint_id == j)
          body_level[b] = std::max(body_level[b], static_cast<int>(i) + 1);
      }
    }
  }
  for (int g = 0; g < m.ngeom; ++g) geom_level_.push_back(body_level[m.geom_bodyid[g]]);
  for (const GeomPair& p : collisionPairs(&m)) {
    // MuJoCo's order within a pair puts the capsule first.
    if (m.geom_type[p.g1] == mjGEOM_CAPSULE && m.geom_type[p.g2] == mjGEOM_BOX) {
      capsule_boxes_.push_back({p.g1, p.g2, p.margin});
    }
  }
}

CollisionChecker::~CollisionChecker() { mj_deleteData(data_); }

void CollisionChecker::setConfiguration(const double* q) {
  const auto& joints = scene_->joints();
  for (std::size_t i = 0; i < joints.size(); ++i) data_->qpos[joints[i].qpos_address] = q[i];
  mj_kinematics(&scene_->model(), data_);
}

double CollisionChecker::gap(const CapsuleBox& pair) const {
  const mjModel& m = scene_->model();
  const int c = pair.capsule, b = pair.box;
  const Vec3 capsule = vec(data_->geom_xpos + 3 * c), box = vec(data_->geom_xpos + 3 * b);
  // Farther apart than their bounding spheres reach: apart by more than the margin.
  const double reach = m.geom_rbound[c] + m.geom_rbound[b] + pair.margin;
  if (geometry::norm2(capsule - box) > reach * reach) {
    return std::numeric_limits<double>::infinity();
  }
  const double* axis = data_->geom_xmat + 9 * c;
  return geometry::capsuleBoxGap(capsule, {axis[2], axis[5], axis[8]}, m.geom_size[3 * c + 1],
                                 m.geom_size[3 * c], box, data_->geom_xmat + 9 * b,
                                 vec(m.geom_size + 3 * b));
}

bool CollisionChecker::exactContact(int limit) const {
  for (const CapsuleBox& p : capsule_boxes_) {
    if (geom_level_[p.capsule] > limit || geom_level_[p.box] > limit) continue;
    if (gap(p) <= p.margin) return true;
  }
  return false;
}

bool CollisionChecker::isColliding(const double* q) {
  setConfiguration(q);
  mj_collision(&scene_->model(), data_);
  ++collision_checks_;
  return data_->ncon > 0 || exactContact(kAllLevels);
}

bool CollisionChecker::isPrefixColliding(const double* q, std::size_t joints) {
  std::vector<double>& full = prefix_q_;
  full.assign(dof(), 0.0);
  std::copy(q, q + std::min(joints, dof()), full.begin());
  setConfiguration(full.data());
  mj_collision(&scene_->model(), data_);
  ++collision_checks_;
  const int limit = static_cast<int>(joints);
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    if (geom_level_[c.geom1] <= limit && geom_level_[c.geom2] <= limit) return true;
  }
  return exactContact(limit);
}

std::array<double, 3> CollisionChecker::endEffector(const double* q) {
  setConfiguration(q);
  const mjtNum* p = data_->site_xpos + 3 * scene_->siteId();
  return {p[0], p[1], p[2]};
}

EndEffectorPose CollisionChecker::endEffectorPose(const double* q) {
  setConfiguration(q);
  const int site = scene_->siteId();
  const mjtNum* p = data_->site_xpos + 3 * site;
  EndEffectorPose pose;
  pose.position = {p[0], p[1], p[2]};
  mju_mat2Quat(pose.orientation.data(), data_->site_xmat + 9 * site);
  return pose;
}

std::vector<Contact> CollisionChecker::contacts(const double* q) {
  setConfiguration(q);
  mj_collision(&scene_->model(), data_);
  ++collision_checks_;
  std::vector<Contact> out;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    out.push_back({scene_->geomName(c.geom1), scene_->geomName(c.geom2), -c.dist});
  }
  for (const CapsuleBox& p : capsule_boxes_) {
    const mjContact* begin = data_->contact;
    const mjContact* end = begin + data_->ncon;
    const bool reported = std::any_of(begin, end, [&](const mjContact& c) {
      return (c.geom1 == p.capsule && c.geom2 == p.box) ||
             (c.geom1 == p.box && c.geom2 == p.capsule);
    });
    if (reported) continue;
    const double g = gap(p);
    if (g <= p.margin) {
      out.push_back({scene_->geomName(p.capsule), scene_->geomName(p.box), -g, true});
    }
  }
  return out;
}

}  // namespace mpm::mujoco
