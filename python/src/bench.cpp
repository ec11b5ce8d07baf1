// mpm.bench: `mpm bench` itself (the same code, the same options), so that a Python user
// gets OMPL Benchmark logs, the merged database and its report exactly as the tool writes
// them; the database path comes back for sqlite3 or pandas.
#include <filesystem>
#include <string>
#include <vector>

#include "bindings.h"
#include "cli/arguments.h"
#include "cli/exit_codes.h"
#include "commands.h"

namespace mpm::python {
namespace {

std::string runBench(const std::string& tasks, const std::string& planners, double time_limit,
                     const std::string& out, const py::kwargs& options) {
  std::vector<std::string> argv = {
      "--tasks", tasks, "--planners", planners, "--time-limit", py::str(py::float_(time_limit)),
      "--out",   out};
  bool report = true;
  for (const auto& [key, value] : options) {
    std::string name = py::str(key);
    if (name == "report") {
      report = value.cast<bool>();
      continue;
    }
    for (char& c : name) c = c == '_' ? '-' : c;  // checks_per_step -> --checks-per-step
    argv.push_back("--" + name);
    argv.push_back(py::str(value));
  }
  if (!report) argv.push_back("--no-report");
  int code = 0;
  {
    py::gil_scoped_release released;
    code = apps::kBenchCommand.run(argv);
  }
  if (code != cli::kExitSolved) {
    throw std::runtime_error("mpm bench ended with exit code " + std::to_string(code));
  }
  const std::filesystem::path folder(out);
  return (report ? folder / "results.db" : folder).string();
}

}  // namespace

void defineBench(py::module_& m) {
  m.def("bench", &runBench, py::arg("tasks"), py::arg("planners"), py::arg("time_limit"),
        py::arg("out"), R"doc(
Runs `mpm bench` (docs/BENCHMARK.md): every planner of `planners` ("lattice-astar,rrtconnect",
with :key=value parameters) on every task of the task file `tasks`, OMPL Benchmark logs into
`out`, then merged into out/results.db with ompl_benchmark_statistics and reported (its
plots beside it). Keyword options are the tool's, with underscores: runs, memory_limit,
shard ("i/N"), checks_per_step, checker ("native" | "mujoco"), motion_check, seed, first,
scene, robot, map, site; report=False writes the logs only. Returns the database's path
(`out` itself with report=False). Bad options raise ValueError with the tool's message.
)doc");
}

}  // namespace mpm::python
