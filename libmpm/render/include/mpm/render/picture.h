#pragma once
// What a picture of a scene shows besides the scene itself: the arm in one or more poses, the
// end effector's trace along a plan, and the goal: a point with a tolerance disc (an xy
// goal) or sphere (a 3D position goal). Both renderers draw a Picture the same way, with the
// same colours; the 2D drawer and the top view drop the z of the trace and the goal.

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "mpm/render/camera.h"
#include "mpm/render/drawing.h"
#include "mpm/render/image.h"
#include "mpm/render/view.h"

namespace mpm::render {

struct ArmPose {
  std::vector<double> q;  ///< radians, one per joint
  double opacity = 1.0;   ///< < 1: faded (the goal pose of a plan)
};

struct GoalMarker {
  enum class Shape {
    kDisc,    ///< an xy goal: a disc in the horizontal plane through `point`
    kSphere,  ///< a position goal: a ball about `point`
  };
  Point3 point{0.0, 0.0, 0.0};
  double radius = 0.0;  ///< the goal tolerance; 0: only the point (a configuration goal's)
  Shape shape = Shape::kDisc;

  Point xy() const { return {point[0], point[1]}; }
};

struct Picture {
  std::vector<ArmPose> poses;  ///< painted in order, over everything else
  std::vector<Point3> trace;   ///< end-effector positions along a plan, world frame
  /// Trace points after this index are drawn faded: the part of the plan an animation has
  /// not reached yet.
  std::size_t trace_done = std::numeric_limits<std::size_t>::max();
  std::optional<GoalMarker> goal;
};

/// The colours and sizes of what a Picture adds to the scene.
namespace style {
constexpr double kFadedOpacity = 0.35;  ///< goal poses, the trace still to come
constexpr Rgba kTrace{0.80, 0.10, 0.45, 1.0};
constexpr double kTraceWidthPixels = 2.5;
constexpr Rgba kGoal{0.15, 0.65, 0.25, 1.0};
constexpr double kGoalRegionAlpha = 0.35;
constexpr double kGoalDotPixels = 4.0;  ///< radius of the dot at the goal point
/// In a perspective view, sizes are fractions of the scene sphere's radius.
constexpr double kTraceBeadFraction = 0.006;  ///< a bead at each state of the trace
constexpr double kGoalDotFraction = 0.035;
}  // namespace style

/// Draws pictures of one scene in one view.
class PictureRenderer {
 public:
  virtual ~PictureRenderer() = default;
  virtual Image render(const Picture& picture) = 0;
  /// "mujoco (...)" or "2d": how the summary says which renderer drew.
  virtual std::string name() const = 0;
};

}  // namespace mpm::render
