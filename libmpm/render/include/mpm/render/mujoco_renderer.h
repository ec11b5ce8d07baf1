#pragma once
// MuJoCo's own renderer, offscreen: the model as MJCF describes it (materials, lights,
// shadows), seen either from straight above or through a perspective Camera.
//
// From above, the camera is a perspective one so far away (100 times the scene's extent)
// that the view is orthographic to a fraction of a pixel, framed so the plane of the arm
// maps to pixels exactly as View says; the trace and goal are drawn in that plane. Through
// a Camera, they are drawn where they are in 3D, the trace with a bead at each state.
// Poses after the first and the Picture's overlays are added to MuJoCo's scene as extra
// geoms (picture_geoms.h).
//
// The OpenGL context comes from EGL on Mesa's surfaceless platform (llvmpipe, on the CPU):
// no display, no window. llvmpipe renders the same bytes on every run.

#include <memory>
#include <string>

#include "mpm/mujoco/scene.h"
#include "mpm/render/camera.h"
#include "mpm/render/picture.h"
#include "mpm/render/view.h"

namespace mpm::render {

class MujocoRenderer : public PictureRenderer {
 public:
  /// nullptr, with the reason in `why`, when no OpenGL context can be made.
  static std::unique_ptr<MujocoRenderer> create(std::shared_ptr<const mujoco::Scene> scene,
                                                const View& view, std::string* why);
  /// Through `camera` (requireValid: throws std::invalid_argument on a bad one), width x
  /// height pixels.
  static std::unique_ptr<MujocoRenderer> create(std::shared_ptr<const mujoco::Scene> scene,
                                                const Camera& camera, int width, int height,
                                                std::string* why);
  ~MujocoRenderer() override;
  MujocoRenderer(const MujocoRenderer&) = delete;
  MujocoRenderer& operator=(const MujocoRenderer&) = delete;

  /// A picture with no pose shows the arm at the model's reference configuration.
  Image render(const Picture& picture) override;
  /// "mujoco (EGL, <OpenGL renderer>)".
  std::string name() const override;

 private:
  struct Impl;
  explicit MujocoRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace mpm::render
