#pragma once
// The bad-input suite: every case runs `mpm` as a user would and must fail cleanly -- the
// documented exit code (apps/cli/exit_codes.h, docs/CLI.md), a message on stderr naming the
// input and its offending value, no crash or sanitizer report, and no output file, not even
// a temporary one, left behind.

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "run_command.h"

namespace mpm::test {

struct BadInput {
  std::string name;  ///< the test's name: letters, digits and '_'
  /// After "mpm ". Placeholders: {dir} the folder of BadInputFiles, {scenes} the shipped
  /// scenes, {out} this case's output path (add the extension the command wants).
  std::string args;
  int exit_code;
  /// Each must appear on stderr (placeholders expanded): the input and the offending value.
  std::vector<std::string> says;
};

inline std::ostream& operator<<(std::ostream& out, const BadInput& c) { return out << c.name; }

inline std::string caseName(const ::testing::TestParamInfo<BadInput>& info) {
  return info.param.name;
}

/// Small files of every kind of bad input, written once per test program into a folder of
/// its own (tests run as separate processes under ctest, each with its own folder).
class BadInputFiles {
 public:
  static const std::string& dir() {
    static const std::string d = tempPath("bad_input");
    return d;
  }
  static void write(const std::string& name, const std::string& content) {
    std::ofstream(dir() + "/" + name, std::ios::binary) << content;
  }
  static void writeAll();
  static void removeAll() { std::filesystem::remove_all(dir()); }
};

inline std::string expand(std::string text, const std::string& out) {
  const std::pair<std::string, std::string> keys[] = {
      {"{dir}", BadInputFiles::dir()}, {"{scenes}", MPM_SCENES_DIR}, {"{out}", out}};
  for (const auto& [key, value] : keys) {
    for (std::size_t at = text.find(key); at != std::string::npos;
         at = text.find(key, at + value.size())) {
      text.replace(at, key.size(), value);
    }
  }
  return text;
}

/// Whether a sanitizer (the suite also runs under the asan preset) reported anything.
inline bool sanitizerReport(const std::string& err) {
  for (const char* mark : {"AddressSanitizer", "LeakSanitizer", "UndefinedBehaviorSanitizer",
                           "runtime error:"}) {
    if (err.find(mark) != std::string::npos) return true;
  }
  return false;
}

/// The files in `dir` whose names start with `prefix`: an output or its temporary file.
inline std::vector<std::string> filesStartingWith(const std::string& dir,
                                                  const std::string& prefix) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.path().filename().string().rfind(prefix, 0) == 0) found.push_back(e.path().string());
  }
  return found;
}

inline void expectRejected(const BadInput& c) {
  const std::string out_name = "out_" + c.name;
  const std::string args = expand(c.args, BadInputFiles::dir() + "/" + out_name);
  const CommandResult r = runMpm(args);
  SCOPED_TRACE("mpm " + args + "\nstderr: " + r.err);
  EXPECT_LT(r.exit_code, 128) << "killed by a signal";
  EXPECT_FALSE(sanitizerReport(r.err));
  EXPECT_EQ(r.exit_code, c.exit_code);
  for (const std::string& s : c.says) {
    const std::string want = expand(s, BadInputFiles::dir() + "/" + out_name);
    EXPECT_NE(r.err.find(want), std::string::npos) << "stderr lacks: " << want;
  }
  EXPECT_EQ(filesStartingWith(BadInputFiles::dir(), out_name), std::vector<std::string>{});
}

/// A parameterised suite of BadInput cases sharing BadInputFiles.
class BadInputTest : public ::testing::TestWithParam<BadInput> {
 protected:
  static void SetUpTestSuite() { BadInputFiles::writeAll(); }
  static void TearDownTestSuite() { BadInputFiles::removeAll(); }
};

}  // namespace mpm::test
