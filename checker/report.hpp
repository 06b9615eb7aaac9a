// The checker's command line, shared by `psp check` and `psp-check`.
#pragma once

namespace psp::check {

// argv[first..] = SCENE TREE [CERT] [--json]. Prints one verdict line (and
// the JSON summary on request) on stdout; exit 0 only when verified.
int main_with_args(const char* program, int argc, char** argv, int first);

}  // namespace psp::check
