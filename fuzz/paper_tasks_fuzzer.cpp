// Fuzz target: the importer of the source paper's .scen task files
// (mpm::importPaperTasks). Any file is either a TaskSet or a TaskFileError; an imported set
// is a valid task set (toJson reads back as the same bytes).

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "mpm/tasks/task_set.h"

namespace {

// The importer reads a path, so every input goes through one file of this process,
// removed at exit.
class InputFile {
 public:
  InputFile()
      : path_((std::filesystem::temp_directory_path() /
               ("mpm_fuzz_paper_tasks_" + std::to_string(::getpid()) + ".scen"))
                  .string()) {}
  ~InputFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

const std::string& inputPath() {
  static const InputFile file;
  return file.path();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(inputPath(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) std::abort();
  }
  mpm::TaskSet set;
  try {
    set = mpm::importPaperTasks(inputPath(), (size & 1) != 0);
  } catch (const mpm::TaskFileError&) {
    return 0;
  }
  const std::string json = mpm::toJson(set);
  const mpm::TaskSet again = mpm::parseTaskSet(json, "imported");  // must not throw
  if (mpm::toJson(again) != json) {
    std::fprintf(stderr, "imported set changed on a round trip:\n%s\n", json.c_str());
    std::abort();
  }
  return 0;
}
