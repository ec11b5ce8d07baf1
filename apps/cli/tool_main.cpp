#include "cli/tool_main.h"

#include <exception>
#include <iostream>

#include "cli/arguments.h"
#include "cli/exit_codes.h"
#include "cli/scene_options.h"

namespace mpm::cli {

int toolMain(const char* name, const char* usage, int argc, char** argv,
             const std::function<int(const std::vector<std::string>&)>& run) {
  std::vector<std::string> args(argv + 1, argv + argc);
  for (const auto& a : args) {
    if (a == "--help") {
      std::cout << usage << "scene options:\n" << sceneOptionsUsage();
      return 0;
    }
  }
  try {
    return run(args);
  } catch (const UsageError& e) {
    std::cerr << name << ": " << e.what() << "\n\n" << usage;
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return kExitInputError;
  }
}

}  // namespace mpm::cli
