#pragma once
// MuJoCo's own answer, without mpm's exact capsule-box test: mj_kinematics + mj_collision,
// a contact or not (what CollisionChecker answered before it added that test). For tests
// that show what MuJoCo 2.2.2 misses, so that a MuJoCo that stops missing it is noticed.

#include <mujoco/mujoco.h>

#include <memory>

#include "mpm/mujoco/scene.h"

namespace mpm::test {

class RawMujoco {
 public:
  explicit RawMujoco(std::shared_ptr<const mujoco::Scene> scene)
      : scene_(std::move(scene)), data_(mj_makeData(&scene_->model())) {}
  ~RawMujoco() { mj_deleteData(data_); }
  RawMujoco(const RawMujoco&) = delete;
  RawMujoco& operator=(const RawMujoco&) = delete;

  bool isColliding(const double* q) {
    const auto& joints = scene_->joints();
    for (std::size_t i = 0; i < joints.size(); ++i) data_->qpos[joints[i].qpos_address] = q[i];
    mj_kinematics(&scene_->model(), data_);
    mj_collision(&scene_->model(), data_);
    return data_->ncon > 0;
  }

 private:
  std::shared_ptr<const mujoco::Scene> scene_;
  mjData* data_;
};

}  // namespace mpm::test
