// psp-check SCENE TREE [CERT] [--json]: the stand-alone checker. It links
// only the checker and psp_core (numbers, Plücker primitives, the parser).
#include "checker/report.hpp"

int main(int argc, char** argv) { return psp::check::main_with_args("psp-check", argc, argv, 1); }
