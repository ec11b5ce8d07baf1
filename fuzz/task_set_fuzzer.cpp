// Fuzz target: the task-set reader (mpm::parseTaskSet). Any text is either a TaskSet or a
// TaskFileError, nothing else escapes; and what mpm reads it writes back (toJson) to a file
// that reads as the same set, byte for byte.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mpm/tasks/task_set.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  mpm::TaskSet set;
  try {
    set = mpm::parseTaskSet(text, "fuzz.json");
  } catch (const mpm::TaskFileError&) {
    return 0;
  }
  const std::string json = mpm::toJson(set);
  const mpm::TaskSet again = mpm::parseTaskSet(json, "round trip");  // must not throw
  if (mpm::toJson(again) != json) {
    std::fprintf(stderr, "task set changed on a round trip:\n%s\n", json.c_str());
    std::abort();
  }
  mpm::requireCompatible(again, set.scene.joints, set.scene.units, "round trip");
  return 0;
}
