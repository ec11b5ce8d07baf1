#pragma once
// A small command-line parser for `mpm SUBCOMMAND --option value ... --flag` (or
// `--option=value`): every option is declared, unknown ones are usage errors, and typed
// getters validate the value and name the option in their error.

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpm::cli {

/// A usage error: exit code 2, message printed with the subcommand's usage line.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Arguments {
 public:
  /// `valued` options take one value, `flags` none. Throws UsageError on an unknown option,
  /// a missing value, a repeated option or a stray positional argument.
  Arguments(const std::vector<std::string>& args, const std::set<std::string>& valued,
            const std::set<std::string>& flags);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  std::optional<std::string> text(const std::string& name) const;

  /// Finite number within [lo, hi]; `fallback` when absent.
  double number(const std::string& name, double fallback, double lo, double hi) const;
  /// Integer within [lo, hi]; `fallback` when absent.
  long integer(const std::string& name, long fallback, long lo, long hi) const;
  /// Comma-separated finite numbers.
  std::optional<std::vector<double>> numbers(const std::string& name) const;
  /// --heuristic (prefix, the default, or l1): whether cfg goals use the prefix distance.
  /// Throws UsageError for any other value.
  bool prefixHeuristic() const;

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

/// Parses a finite double or throws UsageError naming `what`.
double parseNumber(const std::string& what, const std::string& text);

}  // namespace mpm::cli
