#include "cli/args.hpp"

#include <cerrno>
#include <cstdlib>
#include <sstream>

namespace psp::cli {

Args::Args(const std::string& command, int argc, char** argv, int first,
           const std::vector<OptionSpec>& specs,
           const std::map<std::string, std::string>& aliases)
    : command_(command) {
  auto find = [&](const std::string& n) -> const OptionSpec* {
    for (const auto& s : specs)
      if (s.name == n) return &s;
    return nullptr;
  };
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--") {
      for (++i; i < argc; ++i) positional_.push_back(argv[i]);
      break;
    }
    if (a.size() < 2 || a[0] != '-' || (a.size() >= 2 && (std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.'))) {
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(a[1] == '-' ? 2 : 1);
    std::optional<std::string> value;
    if (auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (auto al = aliases.find(name); al != aliases.end()) name = al->second;
    const OptionSpec* spec = find(name);
    if (!spec) throw UsageError("psp " + command + ": unknown option '" + a + "'");
    if (spec->takes_value) {
      if (!value) {
        if (i + 1 >= argc)
          throw UsageError("psp " + command + ": option --" + name + " needs a value");
        value = argv[++i];
      }
      values_[name] = *value;
    } else {
      if (value) throw UsageError("psp " + command + ": option --" + name + " takes no value");
      values_[name] = "1";
    }
  }
}

std::string Args::get(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

std::int64_t Args::get_int(const std::string& name, std::int64_t fallback, std::int64_t lo,
                           std::int64_t hi) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  const std::string& s = it->second;
  char* end = nullptr;
  errno = 0;
  long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno == ERANGE)
    throw UsageError("psp " + command_ + ": --" + name + " '" + s + "' is not an integer");
  if (v < lo || v > hi)
    throw UsageError("psp " + command_ + ": --" + name + " must be in [" + std::to_string(lo) +
                     ", " + std::to_string(hi) + "], got " + s);
  return v;
}

double Args::get_double(const std::string& name, double fallback) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  double v = std::strtod(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0')
    throw UsageError("psp " + command_ + ": --" + name + " '" + it->second + "' is not a number");
  return v;
}

std::string Args::usage(const std::vector<OptionSpec>& specs) {
  std::ostringstream out;
  for (const auto& s : specs) {
    std::string left = "  --" + s.name + (s.takes_value ? " V" : "");
    out << left;
    for (size_t i = left.size(); i < 26; ++i) out << ' ';
    out << s.help << '\n';
  }
  return out.str();
}

std::pair<int, int> parse_shard(const std::string& command, const std::string& text) {
  int i = 0, n = 0;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> i >> slash >> n) || slash != '/' || i < 1 || n < 1 || i > n || !in.eof())
    throw UsageError("psp " + command + ": --shard must be i/N with 1 <= i <= N, got '" + text + "'");
  return {i, n};
}

}  // namespace psp::cli
