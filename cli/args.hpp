// A small command-line parser: "--opt value", "--opt=value", flags, and
// positional arguments, with errors that name the option and the command.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace psp::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::string name;     // without the dashes
  bool takes_value;
  std::string help;
};

class Args {
 public:
  // Parses argv[first..]; throws UsageError on an unknown option or a
  // missing value. Short aliases map to long names (e.g. {"o", "output"}).
  Args(const std::string& command, int argc, char** argv, int first,
       const std::vector<OptionSpec>& specs,
       const std::map<std::string, std::string>& aliases = {});

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const;
  std::int64_t get_int(const std::string& name, std::int64_t fallback, std::int64_t lo,
                       std::int64_t hi) const;
  double get_double(const std::string& name, double fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }
  // Every option given, by name ("1" for a flag).
  const std::map<std::string, std::string>& values() const { return values_; }
  const std::string& command() const { return command_; }

  static std::string usage(const std::vector<OptionSpec>& specs);

 private:
  std::string command_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

// --shard "i/N" with 1 <= i <= N (for batch schedulers); UsageError otherwise.
std::pair<int, int> parse_shard(const std::string& command, const std::string& text);

}  // namespace psp::cli
