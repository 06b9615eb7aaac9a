#include "cli/input.hpp"

#include "cli/args.hpp"

#include <iostream>

namespace psp::cli {

void claim_stdin(const std::string& command, const std::vector<std::pair<std::string, std::string>>& inputs) {
  const std::string* first = nullptr;
  for (const auto& [what, path] : inputs) {
    if (!is_stdin(path)) continue;
    if (first)
      throw UsageError("psp " + command + ": standard input ('-') can be read only once, but " + *first +
                       " and " + what + " both name it");
    first = &what;
  }
}

InputFile::InputFile(const std::string& path, const std::string& what) : path_(path), stdin_(is_stdin(path)) {
  if (stdin_) return;
  file_.open(path, std::ios::binary);
  if (!file_) throw InputError(path, 0, "cannot open the " + what);
}

Scene read_scene_input(const std::string& path) {
  return is_stdin(path) ? read_scene(std::cin, input_name(path)) : read_scene(path);
}

}  // namespace psp::cli
