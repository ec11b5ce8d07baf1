#pragma once
// What the tests of the files under scenes/ share: loading without warnings, composing a
// robot with a map, contacts at a configuration, and finding and classifying the files.

#include <mujoco/mujoco.h>

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace mpm::scene_files {

namespace fs = std::filesystem;

inline const fs::path& scenesDir() {
  static const fs::path dir = fs::path(MPM_SCENES_DIR);
  return dir;
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// mj_loadXML reports both errors (null model) and warnings (model plus text) through the
// same buffer; the caller fails on either.
inline ModelPtr loadModel(const fs::path& file, std::string* message) {
  std::array<char, 1024> error{};
  ModelPtr model(mj_loadXML(file.c_str(), nullptr, error.data(), static_cast<int>(error.size())));
  *message = error.data();
  return model;
}

// A warning (a full contact buffer, say) means a collision answer cannot be trusted, so
// every test fails on one, as in MuJoCo's own test fixture.
class MujocoTest : public ::testing::Test {
 protected:
  MujocoTest() { mju_user_warning = &failOnWarning; }
  ~MujocoTest() override { mju_user_warning = nullptr; }

  // Loads or records a failure with MuJoCo's message; callers ASSERT on the result.
  static ModelPtr load(const fs::path& file) {
    std::string message;
    ModelPtr model = loadModel(file, &message);
    if (!model) {
      ADD_FAILURE() << "mj_loadXML(" << file << ") failed: " << message;
    } else if (!message.empty()) {
      ADD_FAILURE() << "mj_loadXML(" << file << ") warned: " << message;
    }
    return model;
  }

 private:
  static void failOnWarning(const char* message) { ADD_FAILURE() << "MuJoCo warning: " << message; }
};

// A robot and a map composed into a temporary file. MuJoCo 2.2 resolves an include as
// "folder of the main file" + path and so rejects absolute paths: the composition reaches
// scenes/ through a relative path instead of copying files.
class TempScene {
 public:
  TempScene(const std::string& robot, const std::string& map, const std::string& extra_geoms = "") {
    static int counter = 0;
    dir_ = fs::temp_directory_path() /
           ("mpm_scene_files_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(dir_);
    const fs::path rel = fs::relative(scenesDir(), dir_);
    path_ = dir_ / "scene.xml";
    std::ofstream out(path_);
    out << "<mujoco model=\"composed\">\n"
        << "  <include file=\"" << (rel / "robots" / (robot + ".xml")).generic_string() << "\"/>\n"
        << "  <include file=\"" << (rel / "maps" / (map + ".xml")).generic_string() << "\"/>\n";
    if (!extra_geoms.empty()) out << "  <worldbody>" << extra_geoms << "</worldbody>\n";
    out << "</mujoco>\n";
  }
  ~TempScene() {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  TempScene(const TempScene&) = delete;
  TempScene& operator=(const TempScene&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path dir_;
  fs::path path_;
};

inline std::string name(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : "";
}

struct Contacts {
  std::set<std::string> obstacles;                      // obstacle_* geoms touched
  std::set<std::pair<std::string, std::string>> pairs;  // geom names, sorted in each pair
  int count = 0;
};

// What the planner does per check: kinematics and collision only.
inline Contacts contactsAt(const mjModel* m, const std::vector<double>& q) {
  Contacts result;
  if (static_cast<int>(q.size()) != m->nq) {
    ADD_FAILURE() << "configuration has " << q.size() << " values, model nq = " << m->nq;
    return result;
  }
  DataPtr d(mj_makeData(m));
  std::copy(q.begin(), q.end(), d->qpos);
  mj_kinematics(m, d.get());
  mj_collision(m, d.get());
  result.count = d->ncon;
  for (int i = 0; i < d->ncon; ++i) {
    std::string a = name(m, mjOBJ_GEOM, d->contact[i].geom1);
    std::string b = name(m, mjOBJ_GEOM, d->contact[i].geom2);
    for (const std::string* g : {&a, &b}) {
      if (g->rfind("obstacle_", 0) == 0) result.obstacles.insert(*g);
    }
    result.pairs.insert(std::minmax(a, b));
  }
  return result;
}

inline std::string describe(const Contacts& c) {
  std::ostringstream out;
  out << c.count << " contacts:";
  for (const auto& [a, b] : c.pairs) out << " " << a << "-" << b;
  return out.str();
}

// ---------------------------------------------------------------------------------------
// File discovery.

enum class Kind { kRobot, kMap, kScene, kHorn, kOther };

struct SceneFile {
  fs::path path;  // absolute
  std::string rel;
  Kind kind;
};

inline Kind kindOf(const fs::path& rel) {
  const auto depth = std::distance(rel.begin(), rel.end());
  if (depth == 1) return Kind::kScene;
  if (depth == 2 && *rel.begin() == "robots") return Kind::kRobot;
  if (depth == 2 && *rel.begin() == "maps") return Kind::kMap;
  // OMPL's horn benchmark: whole scenes of their own kind (tests/mujoco/horn_test.cpp).
  if (depth == 2 && *rel.begin() == "horn") return Kind::kHorn;
  return Kind::kOther;
}

inline std::vector<SceneFile> allSceneFiles() {
  std::vector<SceneFile> files;
  if (!fs::is_directory(scenesDir())) return files;
  for (const auto& entry : fs::recursive_directory_iterator(scenesDir())) {
    if (!entry.is_regular_file() || entry.path().extension() != ".xml") continue;
    const fs::path rel = fs::relative(entry.path(), scenesDir());
    files.push_back({entry.path(), rel.generic_string(), kindOf(rel)});
  }
  // Directory order is unspecified; a fixed order keeps test names stable.
  std::sort(files.begin(), files.end(),
            [](const SceneFile& a, const SceneFile& b) { return a.rel < b.rel; });
  return files;
}

inline std::vector<SceneFile> filesOfKind(Kind kind) {
  std::vector<SceneFile> out;
  for (const SceneFile& f : allSceneFiles()) {
    if (f.kind == kind) out.push_back(f);
  }
  return out;
}

// Readable parameters in gtest's failure messages.
inline void PrintTo(const SceneFile& f, std::ostream* out) { *out << f.rel; }

inline std::string testName(const ::testing::TestParamInfo<SceneFile>& info) {
  std::string n = info.param.rel;
  for (char& c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return n;
}

// The spatial arms and the 3D maps (scripts/generate_spatial_scenes.py) keep conventions
// of their own: robots ur5e and panda, maps mbm_*, and scenes named robot_family.
inline bool isSpatial(const SceneFile& f) {
  const std::string stem = fs::path(f.rel).stem().string();
  for (const char* prefix : {"ur5e", "panda", "mbm_"}) {
    if (stem.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

inline std::vector<SceneFile> filesOfKind(Kind kind, bool spatial) {
  std::vector<SceneFile> out;
  for (const SceneFile& f : filesOfKind(kind)) {
    if (isSpatial(f) == spatial) out.push_back(f);
  }
  return out;
}

}  // namespace mpm::scene_files
