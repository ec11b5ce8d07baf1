#pragma once
// MuJoCo's own answer, without mpm's exact capsule-box test: mj_kinematics + mj_collision,
// a contact or not (what CollisionChecker answered before it added that test), as an
// ArmChecker to plan with. For tests that show what MuJoCo 2.2.2 misses, so that a MuJoCo
// that stops missing it is noticed.

#include <mujoco/mujoco.h>

#include <memory>

#include "mpm/lattice/arm_checker.h"
#include "mpm/mujoco/scene.h"

namespace mpm::test {

class RawMujoco : public ArmChecker {
 public:
  explicit RawMujoco(std::shared_ptr<const mujoco::Scene> scene)
      : scene_(std::move(scene)), data_(mj_makeData(&scene_->model())) {}
  ~RawMujoco() override { mj_deleteData(data_); }
  RawMujoco(const RawMujoco&) = delete;
  RawMujoco& operator=(const RawMujoco&) = delete;

  std::size_t dof() const override { return scene_->dof(); }
  bool isColliding(const double* q) override {
    ++collision_checks_;
    setConfiguration(q);
    mj_collision(&scene_->model(), data_);
    return data_->ncon > 0;
  }
  std::array<double, 3> endEffector(const double* q) override {
    setConfiguration(q);
    const mjtNum* p = data_->site_xpos + 3 * scene_->siteId();
    return {p[0], p[1], p[2]};
  }

 private:
  void setConfiguration(const double* q) {
    const auto& joints = scene_->joints();
    for (std::size_t i = 0; i < joints.size(); ++i) data_->qpos[joints[i].qpos_address] = q[i];
    mj_kinematics(&scene_->model(), data_);
  }

  std::shared_ptr<const mujoco::Scene> scene_;
  mjData* data_;
};

}  // namespace mpm::test
