#pragma once
// main() of the stand-alone benchmark tools: --help prints the usage and the scene options,
// a UsageError the message and the usage (exit 2), any other exception its message (exit 1).

#include <functional>
#include <string>
#include <vector>

namespace mpm::cli {

int toolMain(const char* name, const char* usage, int argc, char** argv,
             const std::function<int(const std::vector<std::string>&)>& run);

}  // namespace mpm::cli
