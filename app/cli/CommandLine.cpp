#include "app/cli/CommandLine.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace evograsp::cli {

namespace {
bool isOption(const std::string& s) {
  // "-5" or "-0.3" are values (negative numbers), not options.
  return s.size() > 2 && s[0] == '-' && s[1] == '-';
}

std::optional<double> parseDouble(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return std::nullopt;
  return v;
}
}  // namespace

CommandLine::CommandLine(int argc, char** argv) {
  int i = 1;
  if (i < argc && !isOption(argv[i])) command_ = argv[i++];
  for (; i < argc; ++i) {
    const std::string arg = argv[i];
    if (!isOption(arg)) {
      positionals_.push_back(arg);
      continue;
    }
    const std::string key = arg.substr(2);
    const auto eq = key.find('=');
    if (eq != std::string::npos) {
      values_[key.substr(0, eq)] = key.substr(eq + 1);
    } else if (i + 1 < argc && !isOption(argv[i + 1])) {
      values_[key] = argv[++i];
    } else {
      flags_.insert(key);
    }
  }
}

void CommandLine::accept(const std::set<std::string>& options, const std::set<std::string>& flags,
                         bool positionals) const {
  if (!positionals && !positionals_.empty())
    throw UsageError{"unexpected argument '" + positionals_.front() + "'"};
  for (const auto& [key, value] : values_) {
    if (options.count(key)) continue;
    if (flags.count(key)) throw UsageError{"--" + key + " takes no value (got '" + value + "')"};
    throw UsageError{"unknown option --" + key + " for '" + command_ + "'"};
  }
  for (const auto& f : flags_) {
    if (flags.count(f)) continue;
    if (options.count(f)) throw UsageError{"--" + f + " needs a value"};
    throw UsageError{"unknown option --" + f + " for '" + command_ + "'"};
  }
}

std::optional<std::string> CommandLine::get(const std::string& option) const {
  const auto it = values_.find(option);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string CommandLine::required(const std::string& option) const {
  const auto v = get(option);
  if (!v) throw UsageError{"'" + command_ + "' needs --" + option};
  return *v;
}

std::optional<double> CommandLine::number(const std::string& option) const {
  const auto v = get(option);
  if (!v) return std::nullopt;
  const auto d = parseDouble(*v);
  if (!d || !std::isfinite(*d))
    throw UsageError{"--" + option + " expects a finite number, got '" + *v + "'"};
  return d;
}

std::optional<long> CommandLine::integer(const std::string& option) const {
  const auto v = get(option);
  if (!v) return std::nullopt;
  char* end = nullptr;
  const long n = std::strtol(v->c_str(), &end, 10);
  if (v->empty() || end != v->c_str() + v->size())
    throw UsageError{"--" + option + " expects an integer, got '" + *v + "'"};
  return n;
}

std::optional<std::vector<double>> CommandLine::numbers(const std::string& option) const {
  const auto v = get(option);
  if (!v) return std::nullopt;
  std::string text = *v;
  for (char& c : text)
    if (c == ',') c = ' ';
  std::istringstream in(text);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    const auto d = parseDouble(token);
    if (!d) throw UsageError{"--" + option + ": '" + token + "' is not a number"};
    values.push_back(*d);  // NaN/inf pass here; the command reports them with context
  }
  return values;
}

CommandLine CommandLine::without(const std::string& option) const {
  CommandLine copy = *this;
  copy.values_.erase(option);
  copy.flags_.erase(option);
  return copy;
}

}  // namespace evograsp::cli
