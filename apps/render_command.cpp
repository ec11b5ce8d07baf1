// mpm render: a scene seen from above, with the arm in a configuration or along a plan, as a
// PNG or SVG still or an animated GIF.
#include <algorithm>
#include <cctype>
#include <iostream>
#include <memory>

#include "cli/arguments.h"
#include "cli/exit_codes.h"
#include "cli/joint_values.h"
#include "cli/output_file.h"
#include "cli/scene_options.h"
#include "commands.h"
#include "mpm/lattice/lattice.h"
#include "mpm/mujoco/collision_checker.h"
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
    "                  --out F.png|F.gif|F.svg\n"
    "Draws the scene from above: obstacles, the arm at --config (radians; default all\n"
    "zeros) or, for a plan that `mpm plan --path-out` wrote, in its start pose with the goal\n"
    "pose faded, the end effector's trace and an xy task's goal. A .gif animates the arm\n"
    "along the plan. Give the scene options the plan was made with.\n\n"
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
  std::set<std::string> valued = {"config",   "path",       "width", "height",
                                  "renderer", "frame-step", "out"};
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
    if (!path.empty()) {
      start = path.front();
      goal_pose = render::ArmPose{path.back(), render::style::kFadedOpacity};
    } else {  // an unsolved plan: show its task
      const Lattice lattice(plan.units, scene->jointRanges());
      start = lattice.toRadians(plan.start_units);
      if (plan.goal_units) {
        goal_pose =
            render::ArmPose{lattice.toRadians(*plan.goal_units), render::style::kFadedOpacity};
      }
    }
    if (plan.goal_xy) {
      picture.goal =
          render::GoalMarker{{plan.goal_xy->x, plan.goal_xy->y}, plan.goal_xy->tolerance};
    }
    for (const auto& q : path) {
      const auto p = checker.endEffector(q.data());
      picture.trace.push_back({p[0], p[1]});
    }
  }
  if (goal_pose) picture.poses.push_back(*goal_pose);
  picture.poses.push_back({start, 1.0});

  render::PlanarGeometry geometry(scene);
  render::Bounds bounds = geometry.bounds();
  if (picture.goal) bounds.add(picture.goal->point, picture.goal->radius);
  const render::View view = render::fitView(bounds, width, height);

  std::unique_ptr<render::PictureRenderer> renderer;
  std::string note;
  if (format != Format::kSvg && renderer_name != "2d") {
    std::string why;
    renderer = render::MujocoRenderer::create(scene, view, &why);
    if (!renderer && renderer_name == "mujoco") {
      throw std::runtime_error("--renderer mujoco: no OpenGL context: " + why);
    }
    if (!renderer) note = " (MuJoCo's renderer is unavailable: " + why + ")";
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
  std::cout << "wrote " << out << " (" << what << ") with the "
            << (format == Format::kSvg ? std::string("2d") : renderer->name()) << " renderer"
            << note << "\n";
  return cli::kExitSolved;
}

std::string usage() { return std::string(kUsage) + cli::sceneOptionsUsage(); }

}  // namespace

const Command kRenderCommand{"render", "draw a scene, a configuration or a plan (PNG, GIF, SVG)",
                             &usage, &runRender};

}  // namespace mpm::apps
