// psp-check SCENE TREE [CERT] [--json]: the stand-alone checker. It links
// only the checker and psp_core (numbers, Plücker primitives, the parser).
#include "checker/report.hpp"
#include "exact/core/exit_codes.hpp"

#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
  const int rc = psp::check::main_with_args("psp-check", argc, argv, 1);
  // A verdict nobody received is no verdict (a full disk, a closed pipe).
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::cerr << "psp-check: error writing to standard output\n";
    return rc != psp::kExitOk ? rc : psp::kExitInternal;
  }
  return rc;
}
