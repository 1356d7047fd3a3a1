#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace evograsp::cli {

// A usage mistake: unknown option, missing value, a value that does not parse. Exit code 2.
struct UsageError {
  std::string message;
};

// "--key value" options and "--flag" switches after the command name. Each command states the
// options it knows, so a misspelt option is an error rather than silently ignored.
class CommandLine {
 public:
  CommandLine(int argc, char** argv);

  const std::string& command() const { return command_; }

  // Declares what the command accepts; throws UsageError for anything else given, and for any
  // argument that is not an option unless `positionals` is true.
  void accept(const std::set<std::string>& options, const std::set<std::string>& flags = {},
              bool positionals = false) const;
  // The arguments after the command that are neither options nor their values.
  const std::vector<std::string>& positionals() const { return positionals_; }

  bool has(const std::string& option) const { return values_.count(option) > 0; }
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  std::optional<std::string> get(const std::string& option) const;
  std::string required(const std::string& option) const;
  // Numbers, with the option named in the error when they do not parse.
  std::optional<double> number(const std::string& option) const;
  std::optional<long> integer(const std::string& option) const;
  // A whitespace-separated list of numbers ("1 2 3"); nullopt when the option is absent.
  std::optional<std::vector<double>> numbers(const std::string& option) const;

  // A copy without `option`, for a command that reads an option its own way before handing the
  // rest to a shared parser (compare's per-planner --threads, say).
  CommandLine without(const std::string& option) const;

 private:
  std::string command_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positionals_;
};

}  // namespace evograsp::cli
