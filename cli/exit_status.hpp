// How a command that threw ends: its message on stderr and the exit code of
// exact/core/exit_codes.hpp for what went wrong (docs/exit-codes.md).
#pragma once

#include <string>

namespace psp::cli {

// Call inside a catch block: rethrows the exception in flight, prints why
// the command stopped and returns its exit code. Usage and input errors
// (UsageError, InputError, MalformedFile, std::invalid_argument) give 2,
// limits (LimitError, std::bad_alloc) 3, anything else 4 -- never 1, which
// is a verdict.
int exit_status_of_exception(const std::string& command);

// The paragraph on exit codes of every command's --help.
extern const char* kExitCodesHelp;

}  // namespace psp::cli
