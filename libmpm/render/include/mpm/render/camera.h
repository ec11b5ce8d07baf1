#pragma once
// A perspective camera around the scene, in the terms of MuJoCo's free camera (mjvCamera):
// it looks at `lookat` from `distance` metres, turned `azimuth` degrees about +z from +x and
// tilted `elevation` degrees (negative: looking down). The pose math is MuJoCo's own, so a
// camera given here matches what `simulate` shows for the same four values.
//
// The default frames the scene: the bounding sphere of every visible geom that does not
// move with the arm, and of every place the arm's geoms can reach in any configuration,
// seen whole through the model's vertical field of view (visual/global fovy).

#include <array>
#include <memory>

#include "mpm/mujoco/scene.h"

namespace mpm::render {

using Point3 = std::array<double, 3>;

struct Camera {
  static constexpr double kDefaultAzimuth = 135.0;    ///< from the front right of +x
  static constexpr double kDefaultElevation = -30.0;  ///< looking down
  double azimuth = kDefaultAzimuth;                   ///< degrees
  double elevation = kDefaultElevation;               ///< degrees, in [-90, 90]
  double distance = 1.0;                              ///< metres, > 0
  Point3 lookat{0.0, 0.0, 0.0};
};

/// Throws std::invalid_argument naming the field and its value for a non-finite field, an
/// elevation outside [-90, 90] or a distance <= 0.
void requireValid(const Camera& camera);

/// Where the camera is and where it looks: unit forward and up vectors (right = forward x up).
struct CameraPose {
  Point3 position, forward, up;
};
CameraPose poseOf(const Camera& camera);

struct Sphere {
  Point3 centre{0.0, 0.0, 0.0};
  double radius = 0.0;
};

/// A sphere holding every visible geom (bounding spheres, MuJoCo's geom_rbound) of the
/// parts that do not move with the arm, and, around the first joint's anchor, every point
/// an arm geom can reach in any configuration. Planes and height fields are floors of no
/// size: left out.
Sphere sceneSphere(const mujoco::Scene& scene);

/// The camera at `azimuth` and `elevation` that sees all of `sphere` (with a small margin)
/// in an image of `aspect` = width / height through a vertical field of view of `fovy`
/// degrees, looking at its centre.
Camera frameSphere(const Sphere& sphere, double fovy, double aspect,
                   double azimuth = Camera::kDefaultAzimuth,
                   double elevation = Camera::kDefaultElevation);

/// Whether every joint of the arm turns about an axis parallel to z, so that the whole arm
/// moves in horizontal planes and a view from above shows all of it.
bool isPlanarArm(const mujoco::Scene& scene);

/// The model's vertical field of view, degrees.
double fieldOfView(const mujoco::Scene& scene);

}  // namespace mpm::render
