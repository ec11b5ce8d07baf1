// Fuzz target: the command-line parser (mpm::cli::Arguments, parseNumber, the scene
// options, and snapping a --start list to the lattice as `mpm plan` does). The input is an
// argument vector, arguments separated by NUL bytes as in argv. Any vector is either parsed
// or a UsageError; typed getters return only values inside their bounds; a snapped
// configuration is on the lattice or an std::invalid_argument.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/arguments.h"
#include "cli/scene_options.h"
#include "mpm/lattice/lattice.h"

namespace {

using mpm::cli::UsageError;

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "%s\n", what.c_str());
  std::abort();
}

std::vector<std::string> argumentsOf(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args;
  if (size == 0) return args;
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current += static_cast<char>(data[i]);
    }
  }
  args.push_back(current);
  return args;
}

// The typed getters on one option, with the bounds the commands use.
void getters(const mpm::cli::Arguments& a, const std::string& name) {
  try {
    const double v = a.number(name, 0.5, 0.0, 3600.0);
    if (!(v >= 0.0 && v <= 3600.0)) broken("number() outside its bounds");
  } catch (const UsageError&) {
  }
  try {
    const long v = a.integer(name, 1, 1, 1000000);
    if (v < 1 || v > 1000000) broken("integer() outside its bounds");
  } catch (const UsageError&) {
  }
  try {
    if (auto list = a.numbers(name)) {
      if (list->empty()) broken("numbers() gave an empty list");
      for (double v : *list) {
        if (!std::isfinite(v)) broken("numbers() gave a value that is not finite");
      }
    }
  } catch (const UsageError&) {
  }
}

// Snaps --start onto a lattice of one wrapping and one limited joint.
void snap(const mpm::cli::Arguments& a) {
  static const mpm::Lattice lattice(256,
                                    {{"wraps", true, 0.0, 0.0}, {"limited", false, -2.5, 2.5}});
  try {
    const auto q = a.numbers("start");
    if (!q) return;
    const mpm::LatticeConfig c = lattice.nearest(*q);
    if (!lattice.contains(c)) broken("nearest() is off the lattice");
  } catch (const UsageError&) {
  } catch (const std::invalid_argument&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> args = argumentsOf(data, size);
  for (const std::string& arg : args) {
    try {
      if (!std::isfinite(mpm::cli::parseNumber("arg", arg))) broken("parseNumber: not finite");
    } catch (const UsageError&) {
    }
  }
  std::set<std::string> valued = mpm::cli::sceneOptionNames();
  valued.insert({"tasks", "first", "time-limit", "start", "goal", "out", "seed"});
  static const std::set<std::string> flags = {"quiet", "json"};
  try {
    const mpm::cli::Arguments parsed(args, valued, flags);
    for (const std::string& name : valued) getters(parsed, name);
    mpm::cli::sceneSource(parsed);
    snap(parsed);
  } catch (const UsageError&) {
  }
  return 0;
}
