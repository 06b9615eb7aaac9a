// Checking a certified potentially visible set (SPEC §8): `psp check --pvs
// DIR` reads DIR/scene.off once, then verifies every DIR/objects/K.pspquery
// with its DIR/objects/K.pspvcert (written by `psp pvs --certify DIR`;
// docs/visible-certificate-format.md, "The PVS directory") by check_visible,
// one object at a time. Every query must be from one source. A DIR of view
// cells (`psp pvs --cells ... --certify DIR`: DIR/cells/ instead of
// DIR/objects/) is checked cell by cell (checker/pvs_cells_check.hpp).
#pragma once

#include "checker/checker.hpp"

#include <chrono>
#include <string>
#include <vector>

namespace psp::check {

constexpr const char* kPvsObjects = "objects";
constexpr const char* kPvsCells = "cells";

struct PvsVerdict {
  bool verified = false;        // every object verified, and there is one at least
  bool malformed = false;       // DIR, its scene.off or objects/ missing or unreadable, no query (exit 2)
  bool limit_exceeded = false;  // --time-limit or out of memory (exit 3)
  bool internal_error = false;  // exit 4
  std::string message;          // the summary line
  long visible = 0, hidden = 0;  // verified answers
  struct Rejection {
    std::string file;     // objects/K.pspquery (or an orphan objects/K.pspvcert)
    std::string message;  // check_visible's verdict line (REJECTED: FILE:LINE: reason)
  };
  std::vector<Rejection> rejected;
  // A DIR of view cells (DIR/cells/, checker/pvs_cells_check.hpp): per cell,
  // in order, its verified and rejected answers; empty for one source.
  struct Cell {
    long cell = 0;
    long visible = 0, hidden = 0, rejected = 0;
  };
  std::vector<Cell> cells;
  std::int64_t work = 0, certificate_bytes = 0;
  double seconds = 0;
};

// Never throws on bad input.
PvsVerdict check_pvs_dir(const std::string& dir, double time_limit = 0);

// Shared by the single-source and the view-cell checks:
// The seconds left of time_limit (0: no limit) since start, for the next
// check_visible; a limit that ran out still gives it a moment, so it stops.
double seconds_left(double time_limit, std::chrono::steady_clock::time_point start);
// check_visible stopped at `where` (a limit, or an internal error): v says
// so, counting the answers verified before it (`counted`: "objects", ...).
void stopped_at(PvsVerdict& v, const Verdict& one, double time_limit, const std::string& where,
                const std::string& counted);

}  // namespace psp::check
