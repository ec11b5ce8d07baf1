#include "cli/arguments.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace mpm::cli {

Arguments::Arguments(const std::vector<std::string>& args, const std::set<std::string>& valued,
                     const std::set<std::string>& flags) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + a + "'");
    // --name value, or GNU's --name=value (which also lets a value start with '-').
    const std::size_t equals = a.find('=');
    const bool attached = equals != std::string::npos;
    const std::string name = a.substr(2, attached ? equals - 2 : std::string::npos);
    if (flags.count(name)) {
      if (attached) throw UsageError("option --" + name + " takes no value");
      if (!flags_.insert(name).second) throw UsageError("option --" + name + " given twice");
    } else if (valued.count(name)) {
      if (!attached && i + 1 >= args.size()) {
        throw UsageError("option --" + name + " needs a value");
      }
      const std::string value = attached ? a.substr(equals + 1) : args[++i];
      if (!values_.emplace(name, value).second) {
        throw UsageError("option --" + name + " given twice");
      }
    } else {
      throw UsageError("unknown option '" + (attached ? "--" + name : a) + "'");
    }
  }
}

std::optional<std::string> Arguments::text(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

double parseNumber(const std::string& what, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || errno == ERANGE || !std::isfinite(v)) {
    throw UsageError(what + ": '" + text + "' is not a finite number");
  }
  return v;
}

double Arguments::number(const std::string& name, double fallback, double lo, double hi) const {
  auto t = text(name);
  if (!t) return fallback;
  const double v = parseNumber("--" + name, *t);
  if (v < lo || v > hi) {
    std::ostringstream msg;
    msg << "--" << name << ": " << *t << " is outside [" << lo << ", " << hi << "]";
    throw UsageError(msg.str());
  }
  return v;
}

long Arguments::integer(const std::string& name, long fallback, long lo, long hi) const {
  auto t = text(name);
  if (!t) return fallback;
  const char* begin = t->c_str();
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(begin, &end, 10);
  if (t->empty() || end != begin + t->size()) {
    throw UsageError("--" + name + ": '" + *t + "' is not an integer");
  }
  // Beyond long's range (ERANGE) is beyond [lo, hi] too: say so rather than "not an integer".
  if (errno == ERANGE || v < lo || v > hi) {
    throw UsageError("--" + name + ": " + *t + " is outside [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  }
  return v;
}

std::optional<std::vector<double>> Arguments::numbers(const std::string& name) const {
  auto t = text(name);
  if (!t) return std::nullopt;
  std::vector<double> out;
  std::stringstream in(*t);
  std::string item;
  int index = 0;
  while (std::getline(in, item, ',')) {
    out.push_back(parseNumber("--" + name + " value " + std::to_string(index++), item));
  }
  if (out.empty() || (!t->empty() && t->back() == ',')) {
    throw UsageError("--" + name + ": '" + *t + "' is not a comma-separated list of numbers");
  }
  return out;
}

bool Arguments::prefixHeuristic() const {
  const std::string heuristic = text("heuristic").value_or("prefix");
  if (heuristic != "prefix" && heuristic != "l1") {
    throw UsageError("--heuristic: '" + heuristic + "' is not prefix or l1");
  }
  return heuristic == "prefix";
}

}  // namespace mpm::cli
