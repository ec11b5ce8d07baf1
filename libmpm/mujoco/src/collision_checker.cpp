#include "mpm/mujoco/collision_checker.h"

#include <mujoco/mujoco.h>

#include <algorithm>

namespace mpm::mujoco {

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
}

CollisionChecker::~CollisionChecker() { mj_deleteData(data_); }

void CollisionChecker::setConfiguration(const double* q) {
  const auto& joints = scene_->joints();
  for (std::size_t i = 0; i < joints.size(); ++i) data_->qpos[joints[i].qpos_address] = q[i];
  mj_kinematics(&scene_->model(), data_);
}

bool CollisionChecker::isColliding(const double* q) {
  setConfiguration(q);
  mj_collision(&scene_->model(), data_);
  ++collision_checks_;
  return data_->ncon > 0;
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
  return false;
}

std::array<double, 3> CollisionChecker::endEffector(const double* q) {
  setConfiguration(q);
  const mjtNum* p = data_->site_xpos + 3 * scene_->siteId();
  return {p[0], p[1], p[2]};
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
  return out;
}

}  // namespace mpm::mujoco
