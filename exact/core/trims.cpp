#include "exact/core/trims.hpp"

#include <stdexcept>

namespace psp {

const TrimInfo& trim_info(Trim t) {
  for (const auto& i : kTrims)
    if (i.trim == t) return i;
  throw std::logic_error("trim_info: a trim without a row in kTrims");
}

std::optional<Trim> find_trim(const std::string& name) {
  for (const auto& i : kTrims)
    if (name == i.name || name == i.option) return i.trim;
  return std::nullopt;
}

std::string trim_options_list() {
  std::string s;
  for (size_t k = 0; k < kTrims.size(); ++k)
    s += (k == 0 ? "" : k + 1 == kTrims.size() ? " or " : ", ") + std::string(kTrims[k].option);
  return s;
}

Trim parse_trim(const std::string& name) {
  if (const auto t = find_trim(name)) return *t;
  throw std::invalid_argument("unknown trim '" + name + "' (" + trim_options_list() + ")");
}

std::string to_string(Trim t) { return trim_info(t).name; }

}  // namespace psp
