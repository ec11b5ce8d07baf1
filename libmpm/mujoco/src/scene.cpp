#include "mpm/mujoco/scene.h"

#include <mujoco/mujoco.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mpm::mujoco {
namespace {

constexpr int kErrorSize = 1000;

const char* jointTypeName(int type) {
  switch (type) {
    case mjJNT_FREE:
      return "free";
    case mjJNT_BALL:
      return "ball";
    case mjJNT_SLIDE:
      return "slide";
    case mjJNT_HINGE:
      return "hinge";
    default:
      return "unknown";
  }
}

std::string name(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? std::string(n) : std::string();
}

void requireReadable(const std::string& path, const char* role) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw SceneError(std::string(role) + " file '" + path + "' does not exist");
  }
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw SceneError(std::string(role) + " file '" + path + "' is not a regular file");
  }
  std::ifstream in(path);
  if (!in) throw SceneError(std::string(role) + " file '" + path + "' cannot be read");
  if (in.peek() == std::ifstream::traits_type::eof()) {
    throw SceneError(std::string(role) + " file '" + path + "' is empty");
  }
}

std::string xmlAttribute(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '"':
        out += "&quot;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Loads MJCF text through MuJoCo's virtual file system, so composition needs no temporary
// files. Included files with absolute paths are read from disk by MuJoCo itself.
mjModel* loadFromString(const std::string& xml, char* error) {
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: never on the stack
  mj_defaultVFS(vfs.get());
  const char* kName = "mpm_inline_scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(xml.size())) != 0) {
    std::snprintf(error, kErrorSize, "cannot place the MJCF text in MuJoCo's VFS");
    return nullptr;
  }
  const int index = mj_findFileVFS(vfs.get(), kName);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  mjModel* model = mj_loadXML(kName, vfs.get(), error, kErrorSize);
  mj_deleteVFS(vfs.get());
  return model;
}

std::string trimmed(const char* s) {
  std::string out(s);
  while (!out.empty() && std::isspace(static_cast<unsigned char>(out.back()))) out.pop_back();
  return out;
}

// Tendons and equality constraints couple joints (or bodies) that the planner moves
// independently, so a model with them is not an arm it can plan for. The message names
// what is coupled, so that the user knows which element to remove.
std::string tendonProblem(const mjModel* m) {
  for (int t = 0; t < m->ntendon; ++t) {
    std::string joints;
    for (int w = m->tendon_adr[t]; w < m->tendon_adr[t] + m->tendon_num[t]; ++w) {
      if (m->wrap_type[w] != mjWRAP_JOINT) continue;
      joints += (joints.empty() ? " joint '" : ", joint '") +
                name(m, mjOBJ_JOINT, m->wrap_objid[w]) + "'";
    }
    std::string tname = name(m, mjOBJ_TENDON, t);
    return "tendon '" + (tname.empty() ? std::to_string(t) : tname) + "'" +
           (joints.empty() ? std::string() : " couples" + joints) +
           "; mpm plans for chains of independent hinge joints, without tendons";
  }
  return {};
}

std::string equalityProblem(const mjModel* m) {
  for (int e = 0; e < m->neq; ++e) {
    const mjtObj object = m->eq_type[e] == mjEQ_JOINT    ? mjOBJ_JOINT
                          : m->eq_type[e] == mjEQ_TENDON ? mjOBJ_TENDON
                                                         : mjOBJ_BODY;
    const char* kind = object == mjOBJ_JOINT ? "joint" : object == mjOBJ_TENDON ? "tendon" : "body";
    std::string what = " " + std::string(kind) + " '" + name(m, object, m->eq_obj1id[e]) + "'";
    if (m->eq_obj2id[e] >= 0) {
      what += " to " + std::string(kind) + " '" + name(m, object, m->eq_obj2id[e]) + "'";
    }
    std::string ename = name(m, mjOBJ_EQUALITY, e);
    return "equality constraint '" + (ename.empty() ? std::to_string(e) : ename) + "' ties" + what +
           "; mpm plans for chains of independent hinge joints, without equalities";
  }
  return {};
}

bool isAncestorOrSelf(const mjModel* m, int ancestor, int body) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (b == ancestor) return true;
  }
  return ancestor == body;
}

}  // namespace

std::string SceneSource::describe() const {
  if (!scene_file.empty()) return "scene '" + scene_file + "'";
  if (!robot_file.empty() && !map_file.empty()) {
    return "robot '" + robot_file + "' + map '" + map_file + "'";
  }
  if (!robot_file.empty()) return "robot '" + robot_file + "'";
  return "inline MJCF";
}

Scene::~Scene() {
  if (model_) mj_deleteModel(model_);
}

std::shared_ptr<const Scene> Scene::load(const SceneSource& source) {
  std::shared_ptr<Scene> scene(new Scene());
  scene->source_ = source;
  char error[kErrorSize] = "";
  if (!source.scene_file.empty()) {
    if (!source.robot_file.empty() || !source.map_file.empty()) {
      throw SceneError("give either a scene file or a robot and a map, not both");
    }
    requireReadable(source.scene_file, "scene");
    scene->model_ = mj_loadXML(source.scene_file.c_str(), nullptr, error, kErrorSize);
  } else if (!source.robot_file.empty()) {
    requireReadable(source.robot_file, "robot");
    std::string top = "<mujoco model=\"mpm_scene\"><include file=\"" +
                      xmlAttribute(std::filesystem::absolute(source.robot_file).string()) + "\"/>";
    if (!source.map_file.empty()) {
      requireReadable(source.map_file, "map");
      top += "<include file=\"" +
             xmlAttribute(std::filesystem::absolute(source.map_file).string()) + "\"/>";
    }
    top += "</mujoco>";
    scene->model_ = loadFromString(top, error);
  } else if (!source.map_file.empty()) {
    throw SceneError("map '" + source.map_file + "' given without a robot");
  } else if (!source.xml.empty()) {
    scene->model_ = loadFromString(source.xml, error);
  } else {
    throw SceneError("no scene given: name a scene file, or a robot and a map");
  }
  if (!scene->model_) {
    throw SceneError("cannot load " + source.describe() + ": " + trimmed(error));
  }
  scene->findArm();
  return scene;
}

void Scene::findArm() {
  const mjModel* m = model_;
  const std::string where = source_.describe();
  if (m->njnt == 0) throw SceneError(where + ": the model has no hinge joints");
  for (const std::string& problem : {tendonProblem(m), equalityProblem(m)}) {
    if (!problem.empty()) throw SceneError(where + ": " + problem);
  }
  for (int j = 0; j < m->njnt; ++j) {
    const int type = m->jnt_type[j];
    const std::string jname = name(m, mjOBJ_JOINT, j);
    if (type != mjJNT_HINGE) {
      std::string what = "joint '" + jname + "' is a " + jointTypeName(type) + " joint";
      if (type == mjJNT_FREE) {
        what += " (body '" + name(m, mjOBJ_BODY, m->jnt_bodyid[j]) + "' is free-floating)";
      }
      throw SceneError(where + ": " + what + "; mpm plans for arms of hinge joints only");
    }
    if (j > 0 && !isAncestorOrSelf(m, m->jnt_bodyid[j - 1], m->jnt_bodyid[j])) {
      throw SceneError(where + ": joint '" + jname +
                       "' is not below the previous joint: the hinges must form one chain");
    }
    if (static_cast<std::size_t>(j) >= kMaxJoints) {
      throw SceneError(where + ": joint '" + jname + "' is hinge " + std::to_string(j + 1) +
                       " of " + std::to_string(m->njnt) + "; mpm plans for up to " +
                       std::to_string(kMaxJoints) + " joints (the lattice's 64-bit state key)");
    }
    ArmJoint joint;
    joint.name = jname;
    joint.joint_id = j;
    joint.qpos_address = m->jnt_qposadr[j];
    joint.wraps = !m->jnt_limited[j];
    joint.lower = m->jnt_range[2 * j];
    joint.upper = m->jnt_range[2 * j + 1];
    if (!joint.wraps && !(joint.lower < joint.upper)) {
      std::ostringstream msg;
      msg << where << ": joint '" << jname << "' has an empty range [" << joint.lower << ", "
          << joint.upper << "]";
      throw SceneError(msg.str());
    }
    joints_.push_back(joint);
  }

  auto listSites = [&] {
    std::string list;
    for (int s = 0; s < m->nsite; ++s) list += (s ? ", '" : "'") + name(m, mjOBJ_SITE, s) + "'";
    return m->nsite ? "sites: " + list : std::string("the model has no sites");
  };
  if (!source_.site.empty()) {
    site_id_ = mj_name2id(m, mjOBJ_SITE, source_.site.c_str());
    if (site_id_ < 0) {
      throw SceneError(where + ": no site named '" + source_.site + "' (" + listSites() + ")");
    }
  } else {
    site_id_ = mj_name2id(m, mjOBJ_SITE, "ee");
    if (site_id_ < 0 && m->nsite == 1) site_id_ = 0;
    if (site_id_ < 0) {
      throw SceneError(where + ": cannot tell the end-effector site: name one, call it 'ee'" +
                       " or keep only one (" + listSites() + ")");
    }
  }
  site_name_ = name(m, mjOBJ_SITE, site_id_);
  if (!isAncestorOrSelf(m, m->jnt_bodyid[joints_.back().joint_id], m->site_bodyid[site_id_])) {
    throw SceneError(where + ": site '" + site_name_ + "' does not move with the last joint '" +
                     joints_.back().name + "'");
  }

  // Distances between consecutive joint anchors and from the last one to the site do not
  // change with the joint angles, so their sums bound the end effector's distance from each
  // joint axis in every configuration.
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  std::vector<double> segment;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const mjtNum* a = d->xanchor + 3 * joints_[i].joint_id;
    const mjtNum* b = i + 1 < joints_.size() ? d->xanchor + 3 * joints_[i + 1].joint_id
                                             : d->site_xpos + 3 * site_id_;
    segment.push_back(std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                (a[2] - b[2]) * (a[2] - b[2])));
  }
  reach_.from_joint.assign(joints_.size(), 0.0);
  double sum = 0.0;
  for (std::size_t i = joints_.size(); i-- > 0;) {
    sum += segment[i];
    reach_.from_joint[i] = sum;
  }
  const mjtNum* base = d->xanchor + 3 * joints_.front().joint_id;
  reach_.base = {base[0], base[1], base[2]};
  mj_deleteData(d);
}

std::vector<JointRange> Scene::jointRanges() const {
  std::vector<JointRange> ranges;
  for (const ArmJoint& j : joints_) ranges.push_back({j.name, j.wraps, j.lower, j.upper});
  return ranges;
}

std::string Scene::geomName(int id) const {
  std::string n = name(model_, mjOBJ_GEOM, id);
  return n.empty() ? "geom " + std::to_string(id) : n;
}

}  // namespace mpm::mujoco
