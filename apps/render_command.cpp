// mpm render: a scene seen from above or through a perspective camera, with the arm in a
// configuration or along a plan, as a PNG or SVG still or an animated GIF.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/arguments.h"
#include "cli/exit_codes.h"
#include "cli/joint_values.h"
#include "cli/output_file.h"
#include "cli/scene_options.h"
#include "commands.h"
#include "mpm/lattice/lattice.h"
#include "mpm/mujoco/collision_checker.h"
#include "mpm/render/camera.h"
#include "mpm/render/gif_codec.h"
#include "mpm/render/mujoco_renderer.h"
#include "mpm/render/planar_drawer.h"
#include "mpm/render/png_codec.h"
#include "mpm/render/svg_writer.h"
#include "plan_reader.h"

namespace mpm::apps {
namespace {

// Without --frame-step, long plans are subsampled to at most this many GIF frames.
constexpr std::size_t kMaxAutoFrames = 100;
// At most this many pixels in all frames of a GIF together (3 bytes each, held at once).
constexpr double kMaxGifPixels = 1 << 28;

const char kUsage[] =
    "usage: mpm render [scene options] [--config a,b,... | --path PLAN.json]\n"
    "                  [--width W] [--height H] [--renderer auto|mujoco|2d] [--frame-step K]\n"
    "                  [--view top|perspective] [--azimuth A] [--elevation E] [--distance D]\n"
    "                  [--lookat x,y,z] --out F.png|F.gif|F.svg\n"
    "Draws the scene: obstacles, the arm at --config (radians; default all zeros) or, for a\n"
    "plan that `mpm plan --path-out` wrote, in its start pose with the goal pose faded, the\n"
    "end effector's trace and the goal (an xy task's tolerance disc, a cfg task's end-effector\n"
    "point). A .gif animates the arm along the plan. Give the scene options the plan was made\n"
    "with.\n\n"
    "  --view V               top (straight down, to scale) or perspective (MuJoCo's renderer\n"
    "                         only); default: top for a planar arm (every joint axis along z),\n"
    "                         perspective for any other\n"
    "  --azimuth A, --elevation E, --distance D, --lookat x,y,z\n"
    "                         the perspective camera as MuJoCo's free camera: degrees about +z\n"
    "                         from +x, degrees of tilt in [-90, 90] (negative looks down),\n"
    "                         metres from the look-at point; any of them implies perspective.\n"
    "                         Default: azimuth 135, elevation -30, looking at the centre of a\n"
    "                         sphere holding the map and all the arm can reach, from where it\n"
    "                         is seen whole\n"
    "  --width W, --height H  image size in pixels, 16..4096 (default 640 x 640)\n"
    "  --renderer R           auto (default: MuJoCo's renderer offscreen if an OpenGL context\n"
    "                         can be made, else 2d), mujoco, or 2d (a plain drawing of the\n"
    "                         geometry's silhouettes); .svg is always 2d\n"
    "  --frame-step K         .gif only: one frame every K steps of the plan, and the last\n"
    "                         (default: the smallest K giving at most 100 frames)\n"
    "scene options:\n";

enum class Format { kPng, kGif, kSvg };

Format formatOf(const std::string& out) {
  std::string lower = out;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  auto endsWith = [&](const char* ext) {
    const std::string e = ext;
    return lower.size() > e.size() && lower.compare(lower.size() - e.size(), e.size(), e) == 0;
  };
  if (endsWith(".png")) return Format::kPng;
  if (endsWith(".gif")) return Format::kGif;
  if (endsWith(".svg")) return Format::kSvg;
  throw cli::UsageError("--out: '" + out + "' does not end in .png, .gif or .svg");
}

// The perspective camera: the options given, the framing default for the others.
render::Camera cameraOption(const cli::Arguments& args, const mujoco::Scene& scene,
                            const std::optional<render::GoalMarker>& goal, int width, int height) {
  render::Sphere seen = render::sceneSphere(scene);
  if (goal) {  // the goal in view too, even out of reach
    const auto& p = goal->point;
    const double d =
        std::hypot(p[0] - seen.centre[0], p[1] - seen.centre[1], p[2] - seen.centre[2]);
    seen.radius = std::max(seen.radius, d + goal->radius);
  }
  const double azimuth = args.number("azimuth", render::Camera::kDefaultAzimuth, -1e6, 1e6);
  const double elevation = args.number("elevation", render::Camera::kDefaultElevation, -90.0, 90.0);
  render::Camera camera = render::frameSphere(
      seen, render::fieldOfView(scene), static_cast<double>(width) / height, azimuth, elevation);
  if (args.has("distance")) {
    camera.distance = args.number("distance", 0.0, 0.0, 1e6);
    if (!(camera.distance > 0.0)) {
      throw cli::UsageError("--distance: " + *args.text("distance") + " is not > 0");
    }
  }
  if (args.has("lookat")) {
    const std::vector<double> v = *args.numbers("lookat");
    if (v.size() != 3) {
      throw cli::UsageError("--lookat: '" + *args.text("lookat") + "' is not three numbers x,y,z");
    }
    camera.lookat = {v[0], v[1], v[2]};
  }
  return camera;
}

// "perspective: azimuth 135 elevation -30 distance 2.5 lookat 0,0,0.3": the options that
// give the same picture again.
std::string describe(const render::Camera& c) {
  std::ostringstream s;
  s.precision(6);
  s << "perspective: azimuth " << c.azimuth << " elevation " << c.elevation << " distance "
    << c.distance << " lookat " << c.lookat[0] << "," << c.lookat[1] << "," << c.lookat[2];
  return s.str();
}

// What the plan's goal looks like: an xy goal's disc at the height of the end effector at
// the start, a cfg goal's end-effector point. (A position goal is a kSphere of its
// tolerance about its point.)
std::optional<render::GoalMarker> goalMarker(const PlanFile& plan, const Lattice& lattice,
                                             mujoco::CollisionChecker& checker,
                                             const std::vector<double>& start) {
  if (plan.goal_xy) {
    const double z = checker.endEffector(start.data())[2];
    return render::GoalMarker{{plan.goal_xy->x, plan.goal_xy->y, z},
                              plan.goal_xy->tolerance,
                              render::GoalMarker::Shape::kDisc};
  }
  if (plan.goal_units) {
    const std::vector<double> q = lattice.toRadians(*plan.goal_units);
    return render::GoalMarker{checker.endEffector(q.data()), 0.0, render::GoalMarker::Shape::kDisc};
  }
  return std::nullopt;
}

std::vector<double> configOption(const cli::Arguments& args, const mujoco::Scene& scene) {
  const std::vector<double> q = *args.numbers("config");
  if (const std::string problem =
          cli::jointValuesProblem(q, scene.jointRanges(), Lattice::kRangeSlack);
      !problem.empty()) {
    throw cli::UsageError("--config: " + problem);
  }
  return q;
}

// Steps 0, K, 2K, ... and always the last one; `k` receives K.
std::vector<std::size_t> frameSteps(std::size_t configurations, long frame_step, std::size_t* k) {
  *k = frame_step > 0 ? static_cast<std::size_t>(frame_step) : 1;
  if (configurations <= 1) return {0};
  const std::size_t moves = configurations - 1;
  if (frame_step <= 0)
    *k = std::max<std::size_t>(1, (moves + kMaxAutoFrames - 2) / (kMaxAutoFrames - 1));
  std::vector<std::size_t> steps;
  for (std::size_t s = 0; s < moves; s += *k) steps.push_back(s);
  steps.push_back(moves);
  return steps;
}

int runRender(const std::vector<std::string>& argv) {
  std::set<std::string> valued = {"config",   "path",       "width",    "height",
                                  "renderer", "frame-step", "out",      "view",
                                  "azimuth",  "elevation",  "distance", "lookat"};
  for (const auto& n : cli::sceneOptionNames()) valued.insert(n);
  const cli::Arguments args(argv, valued, {});
  if (!args.has("out")) throw cli::UsageError("--out is required");
  const std::string out = *args.text("out");
  const Format format = formatOf(out);
  if (args.has("config") && args.has("path")) {
    throw cli::UsageError("give --config or --path, not both");
  }
  const int width = static_cast<int>(args.integer("width", 640, 16, 4096));
  const int height = static_cast<int>(args.integer("height", 640, 16, 4096));
  const std::string renderer_name = args.text("renderer").value_or("auto");
  if (renderer_name != "auto" && renderer_name != "mujoco" && renderer_name != "2d") {
    throw cli::UsageError("--renderer: expected auto, mujoco or 2d, got '" + renderer_name + "'");
  }
  if (format == Format::kSvg && renderer_name == "mujoco") {
    throw cli::UsageError("--renderer mujoco draws pixels: write a .png or .gif (.svg is 2d)");
  }
  if (args.has("frame-step") && format != Format::kGif) {
    throw cli::UsageError("--frame-step applies to .gif output only");
  }
  const long frame_step = args.integer("frame-step", 0, 1, 1L << 30);
  const std::string view_name = args.text("view").value_or("");
  if (!view_name.empty() && view_name != "top" && view_name != "perspective") {
    throw cli::UsageError("--view: expected top or perspective, got '" + view_name + "'");
  }
  bool camera_given = false;
  for (const char* o : {"azimuth", "elevation", "distance", "lookat"}) {
    if (args.has(o) && view_name == "top") {
      throw cli::UsageError(std::string("--") + o +
                            " sets the perspective camera: not with --view top");
    }
    camera_given = camera_given || args.has(o);
  }
  const bool perspective_asked = view_name == "perspective" || camera_given;
  if (perspective_asked && (format == Format::kSvg || renderer_name == "2d")) {
    throw cli::UsageError(
        "the perspective view needs MuJoCo's renderer: the 2d drawer and .svg show the top view");
  }
  cli::requireWritable(out);

  const auto scene = mujoco::Scene::load(cli::sceneSource(args));
  mujoco::CollisionChecker checker(scene);
  render::Picture picture;
  std::vector<std::vector<double>> path;  // the plan's configurations, for the trace and GIF
  std::optional<render::ArmPose> goal_pose;
  std::vector<double> start(scene->dof(), 0.0);
  if (args.has("config")) {
    start = configOption(args, *scene);
  } else if (auto file = args.text("path")) {
    const PlanFile plan = readPlanFile(*file);
    requireFits(plan, scene->jointRanges(), scene->source().describe());
    if (const std::string note = otherSceneNote(plan, scene->source().describe()); !note.empty()) {
      std::cerr << "mpm render: " << note << "\n";
    }
    path = plan.path;
    const Lattice lattice(plan.units, scene->jointRanges());
    if (!path.empty()) {
      start = path.front();
      goal_pose = render::ArmPose{path.back(), render::style::kFadedOpacity};
    } else {  // an unsolved plan: show its task
      start = lattice.toRadians(plan.start_units);
      if (plan.goal_units) {
        goal_pose =
            render::ArmPose{lattice.toRadians(*plan.goal_units), render::style::kFadedOpacity};
      }
    }
    picture.goal = goalMarker(plan, lattice, checker, start);
    for (const auto& q : path) picture.trace.push_back(checker.endEffector(q.data()));
  }
  if (goal_pose) picture.poses.push_back(*goal_pose);
  picture.poses.push_back({start, 1.0});

  render::PlanarGeometry geometry(scene);
  render::Bounds bounds = geometry.bounds();
  if (picture.goal) bounds.add(picture.goal->xy(), picture.goal->radius);
  const render::View view = render::fitView(bounds, width, height);
  // Planar arms are seen to scale from above, as they always were; others in perspective.
  const bool perspective =
      perspective_asked || (view_name.empty() && format != Format::kSvg && renderer_name != "2d" &&
                            !render::isPlanarArm(*scene));

  std::unique_ptr<render::PictureRenderer> renderer;
  std::string note, seen;
  if (format != Format::kSvg && renderer_name != "2d") {
    std::string why;
    if (perspective) {
      const render::Camera camera = cameraOption(args, *scene, picture.goal, width, height);
      renderer = render::MujocoRenderer::create(scene, camera, width, height, &why);
      if (renderer) seen = ", " + describe(camera);
    } else {
      renderer = render::MujocoRenderer::create(scene, view, &why);
    }
    if (!renderer && (renderer_name == "mujoco" || perspective_asked)) {
      throw std::runtime_error(
          std::string(renderer_name == "mujoco" ? "--renderer mujoco" : "the perspective view") +
          ": no OpenGL context: " + why);
    }
    if (!renderer) {
      note = " (MuJoCo's renderer is unavailable: " + why + (perspective ? "; the top view" : "") +
             ")";
    }
  }
  if (!renderer && format != Format::kSvg) {
    renderer = std::make_unique<render::PlanarRenderer>(scene, view);
  }

  std::string bytes;
  std::string what = std::to_string(width) + " x " + std::to_string(height);
  if (format == Format::kSvg) {
    bytes = render::toSvg(render::drawPicture(geometry, view, picture), view);
  } else if (format == Format::kPng) {
    bytes = render::encodePng(renderer->render(picture));
  } else {
    std::vector<render::Image> frames;
    std::size_t k = 1;
    const auto steps = frameSteps(path.size(), frame_step, &k);
    // The palette is made from all frames, so they are all held at once.
    if (static_cast<double>(steps.size()) * width * height > kMaxGifPixels) {
      throw cli::UsageError(std::to_string(steps.size()) + " frames of " + what +
                            " pixels are too many: give a larger --frame-step or a smaller size");
    }
    for (std::size_t s : steps) {
      if (!path.empty()) {
        picture.poses.back().q = path[s];
        picture.trace_done = s;
      }
      frames.push_back(renderer->render(picture));
    }
    bytes = render::encodeGif(frames);
    what += ", " + std::to_string(frames.size()) + " frame" + (frames.size() == 1 ? "" : "s");
    if (steps.size() > 1) what += ", one every " + std::to_string(k) + " steps";
  }
  cli::writeFileAtomically(out, bytes);
  std::cout << "wrote " << out << " (" << what << seen << ") with the "
            << (format == Format::kSvg ? std::string("2d") : renderer->name()) << " renderer"
            << note << "\n";
  return cli::kExitSolved;
}

std::string usage() { return std::string(kUsage) + cli::sceneOptionsUsage(); }

}  // namespace

const Command kRenderCommand{"render", "draw a scene, a configuration or a plan (PNG, GIF, SVG)",
                             &usage, &runRender};

}  // namespace mpm::apps
