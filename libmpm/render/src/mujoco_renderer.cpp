#include "mpm/render/mujoco_renderer.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "egl_context.h"
#include "mpm/render/picture_geoms.h"

namespace mpm::render {
namespace {

// Camera distance in units of the scene's depth: far enough that the perspective of the
// arm's height range is well under a pixel.
constexpr double kCameraDistance = 100.0;

float f(double v) { return static_cast<float>(v); }

// The sphere holding `s` and the point `p` grown by `r`.
Sphere grow(const Sphere& s, const Point3& p, double r) {
  const double d = std::sqrt((p[0] - s.centre[0]) * (p[0] - s.centre[0]) +
                             (p[1] - s.centre[1]) * (p[1] - s.centre[1]) +
                             (p[2] - s.centre[2]) * (p[2] - s.centre[2]));
  return d + r <= s.radius ? s : Sphere{s.centre, d + r};
}

}  // namespace

struct MujocoRenderer::Impl {
  std::unique_ptr<EglContext> gl;
  std::shared_ptr<const mujoco::Scene> scene;
  int width = 0, height = 0;
  std::optional<View> top;       // from above, or else
  std::optional<Camera> camera;  // through this perspective camera
  Sphere sphere;                 // the scene's: perspective sizes and depth range
  mjModel* model = nullptr;      // a copy: the offscreen buffer's size lives in the model
  mjData* data = nullptr;
  mjvScene scn;
  mjvOption option;
  mjvCamera free_camera;  // unused: the GL camera is set directly
  mjrContext context;
  int capacity = 0;
  double plane_z = 0.0;  // height of the arm's plane: where View's scale is exact
  double depth = 1.0;    // half the depth range the camera must see

  ~Impl() {
    if (capacity > 0) mjv_freeScene(&scn);
    if (model && gl && gl->makeCurrent()) mjr_freeContext(&context);
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }

  void reserve(int geoms) {
    if (geoms <= capacity) return;
    if (capacity > 0) mjv_freeScene(&scn);
    capacity = std::max(geoms, 2 * capacity);
    mjv_defaultScene(&scn);
    mjv_makeScene(model, &scn, capacity);
    // Seen from straight above, shadows of lights from above fall beneath what casts them;
    // all they add are artefacts where two obstacles share a face.
    if (top) scn.flags[mjRND_SHADOW] = 0;
  }

  void pose(const std::vector<double>& q) {
    mj_resetData(model, data);
    const auto& joints = scene->joints();
    if (!q.empty()) {
      if (q.size() != joints.size()) {
        throw std::invalid_argument("a configuration of " + std::to_string(q.size()) +
                                    " values for an arm of " + std::to_string(joints.size()) +
                                    " joints");
      }
      for (std::size_t i = 0; i < joints.size(); ++i) data->qpos[joints[i].qpos_address] = q[i];
    }
    mj_forward(model, data);
  }

  // Straight down from far above the view's centre, x to the right and y up; the frustum
  // makes the plane z = plane_z exactly view.height / pixels_per_metre tall.
  mjvGLCamera topCamera() const {
    const double distance = kCameraDistance * depth;
    mjvGLCamera cam;
    std::memset(&cam, 0, sizeof cam);
    cam.pos[0] = f(top->center[0]);
    cam.pos[1] = f(top->center[1]);
    cam.pos[2] = f(plane_z + distance);
    cam.forward[2] = -1.0f;
    cam.up[1] = 1.0f;
    cam.frustum_near = f(distance - depth);
    cam.frustum_far = f(distance + depth);
    cam.frustum_top = f(cam.frustum_near * top->halfHeight() / distance);
    cam.frustum_bottom = -cam.frustum_top;
    return cam;
  }

  // The model's vertical field of view; near and far planes just around `seen`.
  mjvGLCamera perspectiveCamera(const Sphere& seen) const {
    const CameraPose p = poseOf(*camera);
    double d = 0.0;
    for (int i = 0; i < 3; ++i) d += (seen.centre[i] - p.position[i]) * p.forward[i];
    const double margin = 1.1 * seen.radius;
    mjvGLCamera cam;
    std::memset(&cam, 0, sizeof cam);
    for (int i = 0; i < 3; ++i) {
      cam.pos[i] = f(p.position[i]);
      cam.forward[i] = f(p.forward[i]);
      cam.up[i] = f(p.up[i]);
    }
    const double near = std::max(d - margin, 1e-3 * (std::abs(d) + margin));
    cam.frustum_near = f(near);
    cam.frustum_far = f(std::max(d + margin, 2.0 * near));
    cam.frustum_top = f(near * std::tan(0.5 * model->vis.global.fovy * M_PI / 180.0));
    cam.frustum_bottom = -cam.frustum_top;
    return cam;
  }
};

MujocoRenderer::MujocoRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MujocoRenderer::~MujocoRenderer() = default;

namespace {

// The context and the model copy, sized for width x height; nullptr with `why` if either fails.
template <typename Impl>
bool makeContext(Impl& r, int width, int height, std::string* why) {
  r.gl = EglContext::create(why);
  if (!r.gl) return false;
  r.width = width;
  r.height = height;
  r.model = mj_copyModel(nullptr, &r.scene->model());
  r.data = mj_makeData(r.model);
  r.model->vis.global.offwidth = width;
  r.model->vis.global.offheight = height;
  if (r.top) {
    // Seen from straight above, every upward face mirrors the headlight (which sits at the
    // camera) back into it and washes out to white; the model's own lights keep theirs.
    for (float& s : r.model->vis.headlight.specular) s = 0.0f;
  }
  mjv_defaultOption(&r.option);
  mjv_defaultCamera(&r.free_camera);
  mjr_defaultContext(&r.context);
  mjr_makeContext(r.model, &r.context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  if (r.context.offWidth < width || r.context.offHeight < height) {
    *why = "MuJoCo's offscreen buffer is smaller than " + std::to_string(width) + " x " +
           std::to_string(height);
    return false;
  }
  r.sphere = sceneSphere(*r.scene);
  return true;
}

}  // namespace

std::unique_ptr<MujocoRenderer> MujocoRenderer::create(std::shared_ptr<const mujoco::Scene> scene,
                                                       const View& view, std::string* why) {
  auto impl = std::make_unique<Impl>();
  impl->scene = std::move(scene);
  impl->top = view;
  if (!makeContext(*impl, view.width, view.height, why)) return nullptr;
  impl->pose({});
  const int base_joint = impl->scene->joints().front().joint_id;
  impl->plane_z = impl->data->xanchor[3 * base_joint + 2];
  const double half_diagonal = std::hypot(view.width, view.height) / 2 / view.pixels_per_metre;
  impl->depth =
      2.0 * std::max({static_cast<double>(impl->model->stat.extent), half_diagonal, 1e-3});
  return std::unique_ptr<MujocoRenderer>(new MujocoRenderer(std::move(impl)));
}

std::unique_ptr<MujocoRenderer> MujocoRenderer::create(std::shared_ptr<const mujoco::Scene> scene,
                                                       const Camera& camera, int width, int height,
                                                       std::string* why) {
  requireValid(camera);
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("a picture needs a positive size, got " + std::to_string(width) +
                                " x " + std::to_string(height));
  }
  auto impl = std::make_unique<Impl>();
  impl->scene = std::move(scene);
  impl->camera = camera;
  if (!makeContext(*impl, width, height, why)) return nullptr;
  return std::unique_ptr<MujocoRenderer>(new MujocoRenderer(std::move(impl)));
}

std::string MujocoRenderer::name() const { return "mujoco (" + impl_->gl->description() + ")"; }

Image MujocoRenderer::render(const Picture& picture) {
  Impl& r = *impl_;
  if (!r.gl->makeCurrent()) throw std::runtime_error("cannot make the OpenGL context current");
  const mjModel* m = r.model;
  const int per_pose = m->ngeom + m->nsite + 16;
  r.reserve(per_pose * static_cast<int>(picture.poses.size() + 1) + pictureGeomCount(picture) + 16);

  // The first pose brings the world with it; later ones add only what moves.
  r.pose(picture.poses.empty() ? std::vector<double>{} : picture.poses.front().q);
  mjv_updateScene(m, r.data, &r.option, nullptr, &r.free_camera, mjCAT_ALL, &r.scn);
  if (!picture.poses.empty()) {
    for (int i = 0; i < r.scn.ngeom; ++i) {
      if (r.scn.geoms[i].category == mjCAT_DYNAMIC) {
        r.scn.geoms[i].rgba[3] *= static_cast<float>(picture.poses.front().opacity);
      }
    }
  }
  for (std::size_t k = 1; k < picture.poses.size(); ++k) {
    r.pose(picture.poses[k].q);
    const int first = r.scn.ngeom;
    mjv_addGeoms(m, r.data, &r.option, nullptr, mjCAT_DYNAMIC, &r.scn);
    for (int i = first; i < r.scn.ngeom; ++i) {
      r.scn.geoms[i].rgba[3] *= static_cast<float>(picture.poses[k].opacity);
    }
  }

  mjvGLCamera cam;
  if (r.top) {
    // In the plane of the arm, sized in pixels.
    Picture flat = picture;
    for (Point3& p : flat.trace) p[2] = r.plane_z;
    if (flat.goal) flat.goal->point[2] = r.plane_z;
    const double pixel = 1.0 / r.top->pixels_per_metre;
    MarkerSizes sizes;
    sizes.goal_dot_radius = style::kGoalDotPixels * pixel;
    sizes.disc_thickness = sizes.goal_dot_radius / 4;
    addPictureGeoms(flat, sizes, &r.scn);
    cam = r.topCamera();
  } else {
    const double scale = r.sphere.radius;
    MarkerSizes sizes;
    sizes.bead_radius = style::kTraceBeadFraction * scale;
    sizes.goal_dot_radius = style::kGoalDotFraction * scale;
    sizes.disc_thickness = sizes.goal_dot_radius / 4;
    addPictureGeoms(picture, sizes, &r.scn);
    Sphere seen = r.sphere;
    for (const Point3& p : picture.trace) seen = grow(seen, p, sizes.bead_radius);
    if (picture.goal) seen = grow(seen, picture.goal->point, picture.goal->radius);
    cam = r.perspectiveCamera(seen);
  }
  r.scn.camera[0] = r.scn.camera[1] = cam;

  const mjrRect viewport = {0, 0, r.width, r.height};
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  mjr_render(viewport, &r.scn, &r.context);
  std::vector<unsigned char> rgb(3 * static_cast<std::size_t>(r.width) * r.height);
  mjr_readPixels(rgb.data(), nullptr, viewport, &r.context);
  // OpenGL's rows run bottom to top.
  Image image(r.width, r.height);
  const std::size_t row = 3 * static_cast<std::size_t>(r.width);
  for (int y = 0; y < r.height; ++y) {
    std::memcpy(image.row(y), rgb.data() + (r.height - 1 - y) * row, row);
  }
  return image;
}

}  // namespace mpm::render
