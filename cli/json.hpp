// The JSON writer of the command line (exact/core/json_write.hpp), and the
// head every JSON document of psp starts with (docs/json-output.md).
#pragma once

#include "exact/core/json_write.hpp"
#include "exact/core/version.hpp"

#include <string>

namespace psp::cli {

using psp::json_array;
using psp::json_quote;
using psp::JsonObject;

// {"version": "X.Y.Z", "command": "build", ...}: which psp wrote it, and
// which schema of docs/schemas/ it follows.
inline JsonObject json_document(const std::string& command) {
  JsonObject j;
  j.add("version", kVersion).add("command", command);
  return j;
}

}  // namespace psp::cli
