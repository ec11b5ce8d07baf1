#include "mpm/render/camera.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpm::render {
namespace {

// How much larger than the sphere the view is: room for the outline's anti-aliasing.
constexpr double kFrameMargin = 1.05;

double distanceBetween(const mjtNum* a, const mjtNum* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// The geoms a picture shows, as planar_geometry.h chooses them.
bool shown(const mjModel* m, int g) {
  return m->geom_type[g] != mjGEOM_PLANE && m->geom_type[g] != mjGEOM_HFIELD &&
         m->geom_rgba[4 * g + 3] > 0.0f && m->geom_group[g] < 3;
}

void fail(const char* field, double value, const char* want) {
  std::ostringstream msg;
  msg << "camera " << field << ": " << value << " " << want;
  throw std::invalid_argument(msg.str());
}

}  // namespace

void requireValid(const Camera& c) {
  if (!std::isfinite(c.azimuth)) fail("azimuth", c.azimuth, "is not a finite number");
  if (!(c.elevation >= -90.0 && c.elevation <= 90.0))
    fail("elevation", c.elevation, "is outside [-90, 90]");
  if (!(c.distance > 0.0) || !std::isfinite(c.distance))
    fail("distance", c.distance, "is not a finite number > 0");
  for (double v : c.lookat) {
    if (!std::isfinite(v)) fail("lookat", v, "is not a finite number");
  }
}

CameraPose poseOf(const Camera& c) {
  // MuJoCo's mjCAMERA_FREE (mjv_updateCamera).
  const double az = c.azimuth * M_PI / 180.0, el = c.elevation * M_PI / 180.0;
  const double ca = std::cos(az), sa = std::sin(az), ce = std::cos(el), se = std::sin(el);
  CameraPose p;
  p.forward = {ce * ca, ce * sa, se};
  p.up = {-se * ca, -se * sa, ce};
  for (int i = 0; i < 3; ++i) p.position[i] = c.lookat[i] - c.distance * p.forward[i];
  return p;
}

Sphere sceneSphere(const mujoco::Scene& scene) {
  const mjModel* m = &scene.model();
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  // The joint of the arm that moves each body last (-1: the body is fixed), and for each
  // arm joint the sum of anchor-to-anchor distances from the first joint: these do not
  // change with the angles, so with a geom's distance to its joint's anchor they bound how
  // far the geom gets from the first anchor.
  const auto& joints = scene.joints();
  std::vector<int> arm_index(m->njnt, -1);
  for (std::size_t i = 0; i < joints.size(); ++i)
    arm_index[joints[i].joint_id] = static_cast<int>(i);
  std::vector<double> from_first(joints.size(), 0.0);
  for (std::size_t i = 1; i < joints.size(); ++i) {
    from_first[i] = from_first[i - 1] + distanceBetween(d->xanchor + 3 * joints[i - 1].joint_id,
                                                        d->xanchor + 3 * joints[i].joint_id);
  }
  auto movingJoint = [&](int body) {
    for (int b = body; b > 0; b = m->body_parentid[b]) {
      for (int j = m->body_jntadr[b] + m->body_jntnum[b] - 1; j >= m->body_jntadr[b]; --j) {
        if (j >= 0 && arm_index[j] >= 0) return arm_index[j];
      }
    }
    return -1;
  };
  std::vector<Sphere> parts;
  const mjtNum* base = d->xanchor + 3 * joints.front().joint_id;
  Sphere arm{{base[0], base[1], base[2]}, 0.0};
  for (int g = 0; g < m->ngeom; ++g) {
    if (!shown(m, g)) continue;
    const mjtNum* c = d->geom_xpos + 3 * g;
    const int j = movingJoint(m->geom_bodyid[g]);
    if (j < 0) {
      parts.push_back({{c[0], c[1], c[2]}, m->geom_rbound[g]});
    } else {
      const double reach = from_first[j] + distanceBetween(d->xanchor + 3 * joints[j].joint_id, c) +
                           m->geom_rbound[g];
      arm.radius = std::max(arm.radius, reach);
    }
  }
  arm.radius = std::max(arm.radius, scene.reach().total());
  mj_deleteData(d);
  parts.push_back(arm);

  // Centred on the parts' bounding box; the radius then holds every part.
  Point3 lo, hi;
  for (int i = 0; i < 3; ++i) {
    lo[i] = hi[i] = parts.front().centre[i];
    for (const Sphere& s : parts) {
      lo[i] = std::min(lo[i], s.centre[i] - s.radius);
      hi[i] = std::max(hi[i], s.centre[i] + s.radius);
    }
  }
  Sphere all{{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])}, 0.0};
  for (const Sphere& s : parts) {
    const double dx = s.centre[0] - all.centre[0], dy = s.centre[1] - all.centre[1],
                 dz = s.centre[2] - all.centre[2];
    all.radius = std::max(all.radius, std::sqrt(dx * dx + dy * dy + dz * dz) + s.radius);
  }
  all.radius = std::max(all.radius, 1e-3);
  return all;
}

Camera frameSphere(const Sphere& sphere, double fovy, double aspect, double azimuth,
                   double elevation) {
  if (!(fovy > 0.0 && fovy < 180.0) || !(aspect > 0.0)) {
    throw std::invalid_argument("cannot frame a view of fovy " + std::to_string(fovy) +
                                " degrees and aspect " + std::to_string(aspect));
  }
  const double half_v = 0.5 * fovy * M_PI / 180.0;
  const double half_h = std::atan(aspect * std::tan(half_v));
  Camera c;
  c.azimuth = azimuth;
  c.elevation = elevation;
  c.lookat = sphere.centre;
  c.distance = kFrameMargin * sphere.radius / std::sin(std::min(half_v, half_h));
  return c;
}

bool isPlanarArm(const mujoco::Scene& scene) {
  const mjModel* m = &scene.model();
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  bool planar = true;
  for (const auto& j : scene.joints()) {
    const mjtNum* axis = d->xaxis + 3 * j.joint_id;
    planar = planar && std::abs(axis[0]) < 1e-9 && std::abs(axis[1]) < 1e-9;
  }
  mj_deleteData(d);
  return planar;
}

double fieldOfView(const mujoco::Scene& scene) { return scene.model().vis.global.fovy; }

}  // namespace mpm::render
