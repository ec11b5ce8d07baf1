// The planar checker's queries: collision (full and prefix) through the groups of pairs, the
// memo and the boxes around the geoms, with MuJoCo within the band; and its construction.
#include "mpm/mujoco/planar_arm_checker.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "geometry_3d.h"
#include "planar_model.h"
#include "planar_pose.h"
#include "primitive_contacts.h"

namespace mpm::mujoco {

using planar::bitsOf;
using planar::kHashMultiplier;
using planar::kInfinity;
using planar::kMemoBits;
using planar::kTrigBits;

namespace {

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

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

}  // namespace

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

}  // namespace mpm::mujoco
