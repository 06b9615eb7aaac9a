// The checker's command line, shared by `psp check` and `psp-check`.
#pragma once

namespace psp::check {

// argv[first..] = SCENE TREE [CERT] [--json], --cone FILE [--json] or
// --visible DIR [--json]; `-` is standard input. Prints the verdict line, or with --json one JSON
// object (docs/schemas/check*.schema.json), on stdout; returns the exit
// code of docs/exit-codes.md (0 only when verified).
int main_with_args(const char* program, int argc, char** argv, int first);

}  // namespace psp::check
