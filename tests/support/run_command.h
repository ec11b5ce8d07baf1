#pragma once
// Runs the mpm executable as a user would and captures what it prints.

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mjcf.h"

namespace mpm::test {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline CommandResult runMpm(const std::string& args) {
  static int counter = 0;
  const std::string err_file =
      "/tmp/mpm_cli_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + ".err";
  const std::string cmd = shellQuote(MPM_EXECUTABLE) + " " + args + " 2>" + err_file;
  CommandResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  std::remove(err_file.c_str());
  return r;
}

/// The whole content of a file ("" if it cannot be read).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A path in the temporary folder unique to this process and test program.
inline std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("mpm_cli_test_" + std::to_string(getpid()) + "_" + name))
      .string();
}

/// A CLI test on a 2-link planar arm (tests/support/mjcf.h) among `obstacles`, written to a
/// temporary scene file; every file() it hands out is removed after the test.
class SceneFileTest : public ::testing::Test {
 protected:
  explicit SceneFileTest(std::string obstacles) : obstacles_(std::move(obstacles)) {}
  void SetUp() override {
    scene_ = tempPath("scene.xml");
    std::ofstream(scene_) << planarArm(2, 1.0, obstacles_);
  }
  void TearDown() override {
    for (const auto& f : files_) std::filesystem::remove(f);
    std::filesystem::remove(scene_);
  }
  std::string file(const std::string& name) {
    files_.push_back(tempPath(name));
    return files_.back();
  }
  std::string scene_;
  std::vector<std::string> files_;

 private:
  std::string obstacles_;
};

}  // namespace mpm::test
