// The planar checker's poses: forward kinematics of the moving bodies (only those whose
// joints changed), the placing of their geoms, outlines from above, the end effector.
#include <array>
#include <cstdint>

#include "geometry_3d.h"
#include "mpm/mujoco/planar_arm_checker.h"
#include "planar_model.h"
#include "planar_pose.h"
#include "primitive_contacts.h"

namespace mpm::mujoco {

using geometry::Vec3;
using planar::bitsOf;
using planar::rotate;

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
    if (geom.type == mjGEOM_CYLINDER) {
      placed.outline = contact::cylinderShadow(c, placed.axis, geom.size[1], geom.size[0]);
    } else {  // a box with an axis along z: its other two span the outline
      const int u = (geom.up + 1) % 3, v = (geom.up + 2) % 3;
      placed.outline = {c.x, c.y, geom.mat[u], geom.mat[3 + u], geom.size[u], geom.size[v]};
    }
    placed.outline_stale = false;
  }
  return placed.outline;
}

std::array<double, 3> PlanarArmChecker::endEffector(const double* q) {
  computeFrames(q, 0);
  const int b = model_->site_body;
  const Pose::Frame& frame = pose_->frames[b];
  const Vec3 p =
      model_->plane.toWorld(frame.origin + rotate(frame.cos, frame.sin, model_->site_pos));
  return {p.x, p.y, p.z};
}

EndEffectorPose PlanarArmChecker::endEffectorPose(const double* q) {
  if (!fallback_) fallback_ = std::make_unique<CollisionChecker>(scene_);
  return fallback_->endEffectorPose(q);
}

}  // namespace mpm::mujoco
